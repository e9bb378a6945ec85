// host/preview/letterbox.cpp: where the image goes in a window of another size.
#include "preview/letterbox.h"

#include <gtest/gtest.h>

namespace rt {
namespace {

TEST(Letterbox, AtTheImagesOwnSizeItFillsTheWindow) {
    EXPECT_EQ(letterbox(640, 480, 640, 480), (Placement{0, 0, 640, 480}));
    EXPECT_EQ(letterbox(1, 1, 1, 1), (Placement{0, 0, 1, 1}));
}

TEST(Letterbox, AWholeMultipleScalesExactly) {
    EXPECT_EQ(letterbox(320, 240, 640, 480), (Placement{0, 0, 640, 480}));
    EXPECT_EQ(letterbox(320, 240, 160, 120), (Placement{0, 0, 160, 120}));
}

TEST(Letterbox, AWiderWindowGetsBarsLeftAndRight) {
    EXPECT_EQ(letterbox(320, 240, 640, 240), (Placement{160, 0, 320, 240}));
    EXPECT_EQ(letterbox(320, 240, 641, 240), (Placement{160, 0, 320, 240}));  // odd: 160 + 161
}

TEST(Letterbox, ATallerWindowGetsBarsAboveAndBelow) {
    EXPECT_EQ(letterbox(320, 240, 320, 600), (Placement{0, 180, 320, 240}));
}

TEST(Letterbox, OtherSizesKeepTheAspectToTheNearestPixel) {
    // 640x480 into 333x77: the height limits, 77 / 480 of the width is 102.67 -> 103.
    EXPECT_EQ(letterbox(640, 480, 333, 77), (Placement{115, 0, 103, 77}));
    // A sliver of a window still shows one pixel of the image.
    EXPECT_EQ(letterbox(640, 10, 1, 1000), (Placement{0, 499, 1, 1}));
}

TEST(Letterbox, AMinimisedWindowPlacesNothing) {
    EXPECT_EQ(letterbox(640, 480, 0, 0), Placement{});
    EXPECT_EQ(letterbox(640, 480, 100, 0), Placement{});
}

}  // namespace
}  // namespace rt
