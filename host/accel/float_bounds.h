// A double rounded to the float on one side of it, for the boxes the kernels test in float:
// a box so rounded still holds everything the double box held.
#pragma once

#include <cmath>
#include <limits>

namespace rt {

inline float floatBelow(double v) {
    const float f = float(v);
    return double(f) > v ? std::nextafter(f, -std::numeric_limits<float>::infinity()) : f;
}

inline float floatAbove(double v) {
    const float f = float(v);
    return double(f) < v ? std::nextafter(f, std::numeric_limits<float>::infinity()) : f;
}

}  // namespace rt
