// Cuts an image into tiles of at most maxWidth x maxHeight, in bands from y = 0 upward and
// left to right within a band: the order the TGA file stores rows in.
#pragma once

#include <algorithm>
#include <vector>

namespace rt {

struct Tile {
    int x = 0, y = 0, width = 0, height = 0;
};

inline std::vector<Tile> planTiles(int width, int height, int maxWidth, int maxHeight) {
    std::vector<Tile> tiles;
    for (int y = 0; y < height; y += maxHeight)
        for (int x = 0; x < width; x += maxWidth)
            tiles.push_back({x, y, std::min(maxWidth, width - x), std::min(maxHeight, height - y)});
    return tiles;
}

}  // namespace rt
