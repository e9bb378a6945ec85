// host/image/tga.cpp: the tutorial's 24-bit TGA, byte for byte.
#include "image/read_image.h"
#include "image/write_image.h"
#include "image/tga.h"
#include "base/errors.h"
#include "support.h"

#include <gtest/gtest.h>

namespace rt {
namespace {

// A 2 x 2 image whose four pixels are told apart by every channel.
Image twoByTwo() {
    Image image(2, 2);
    image.at(0, 0) = {10, 20, 30};  // bottom left
    image.at(1, 0) = {40, 50, 60};  // bottom right
    image.at(0, 1) = {70, 80, 90};  // top left
    image.at(1, 1) = {100, 110, 120};
    return image;
}

TEST(Tga, HeaderIsTheTutorials) {
    const auto header = tgaHeader(640, 480);
    const std::array<std::uint8_t, 18> expected{0, 0, 2, 0, 0, 0, 0, 0, 0, 0, 0, 0,
                                                0x80, 0x02, 0xE0, 0x01, 24, 0};
    EXPECT_EQ(header, expected);
}

TEST(Tga, HeaderStoresSixteenBitSizes) {
    const auto header = tgaHeader(65535, 258);
    EXPECT_EQ(header[12], 0xFF);
    EXPECT_EQ(header[13], 0xFF);
    EXPECT_EQ(header[14], 0x02);
    EXPECT_EQ(header[15], 0x01);
}

TEST(Tga, RefusesSizesItCannotStore) {
    EXPECT_THROW(tgaHeader(65536, 1), InputError);
    EXPECT_THROW(tgaHeader(1, 0), InputError);
}

TEST(Tga, PixelsAreBgrFromTheBottomRowUp) {
    const test::TemporaryDirectory directory;
    writeImage(twoByTwo(), directory / "four.tga");
    const std::string bytes = test::readText(directory / "four.tga");
    ASSERT_EQ(bytes.size(), 18u + 12u);
    const std::string pixels = bytes.substr(18);
    const std::string expected{30, 20, 10, 60, 50, 40, 90, 80, 70, 120, 110, 100};
    EXPECT_EQ(pixels, expected);
}

TEST(Tga, ReadsBackWhatItWrote) {
    const test::TemporaryDirectory directory;
    writeImage(twoByTwo(), directory / "four.tga");
    EXPECT_EQ(readImage(directory / "four.tga"), twoByTwo());
}

TEST(Png, RoundTripKeepsEveryPixelAndTheOrientation) {
    const test::TemporaryDirectory directory;
    Image image(37, 23);  // odd sizes: no row padding can hide
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x)
            image.at(x, y) = {std::uint8_t(7 * x), std::uint8_t(11 * y), std::uint8_t(x ^ y)};
    writeImage(image, directory / "image.png");
    EXPECT_EQ(readImage(directory / "image.png"), image);
    // PNG stores the top row first: y = 22 comes before y = 0 in the file.
    writeImage(twoByTwo(), directory / "four.png");
    EXPECT_EQ(readImage(directory / "four.png").at(0, 1), (Rgb8{70, 80, 90}));
}

TEST(ImageFormat, FollowsTheExtensionInAnyCase) {
    EXPECT_EQ(imageFormatFor("a.tga"), ImageFormat::tga);
    EXPECT_EQ(imageFormatFor("dir.png/a.TGA"), ImageFormat::tga);
    EXPECT_EQ(imageFormatFor("a.Png"), ImageFormat::png);
}

TEST(ImageFormat, RefusesAnyOtherName) {
    for (const char* name : {"a.jpg", "a", "a.tga.bak", ".png"}) {
        try {
            imageFormatFor(name);
            ADD_FAILURE() << name << " was accepted";
        } catch (const InputError& error) {
            EXPECT_NE(std::string(error.what()).find("write .tga or .png"), std::string::npos);
        }
    }
}

TEST(ImageFormat, RefusesPngsLargerThanStbCanEncode) {
    EXPECT_THROW(checkImageFits(ImageFormat::png, 65535, 65535), InputError);
    EXPECT_NO_THROW(checkImageFits(ImageFormat::png, 4096, 4096));
    EXPECT_NO_THROW(checkImageFits(ImageFormat::tga, 65535, 65535));
}

}  // namespace
}  // namespace rt
