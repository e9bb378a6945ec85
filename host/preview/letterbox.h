// Where the image goes in a window of another size: scaled by one factor in both directions
// (aspect kept), centred, the rest of the window left black. At the window's own size the
// image fills it 1:1, so the window shows the render's pixels exactly.
#pragma once

namespace rt {

struct Placement {
    int x = 0, y = 0, width = 0, height = 0;  // in window pixels, y downward from the top
    friend bool operator==(const Placement&, const Placement&) = default;
};

// imageWidth and imageHeight are at least 1; a window of 0 x 0 (minimised) places nothing.
Placement letterbox(int imageWidth, int imageHeight, int windowWidth, int windowHeight);

}  // namespace rt
