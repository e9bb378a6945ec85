// host/render/render_memory.cpp: the memory a render needs, and the refusal of one that needs more.
#include "render/render_memory.h"

#include "accel/light_cells.h"
#include "layout.h"

#include <gtest/gtest.h>

namespace rt {
namespace {

Scene sized(int width, int height) {
    Scene scene;
    scene.source = "scene.txt";
    scene.width = width;
    scene.height = height;
    scene.sizeLine = 5;
    return scene;
}

TEST(RenderMemory, CountsTheImageTheWriterTheGpuTileAndTheFlags) {
    // 3 bytes a pixel, a 1 MiB TGA band, a GPU tile of 4 bytes a pixel (at most 4 Mi pixels)
    // and its list of workgroups (8 bytes for 64 pixels), a byte of flags a pixel; two variants'
    // covers of the background, a bit for each of the 13 x 2 cells.
    EXPECT_EQ(renderMemoryBytes(sized(100, 10), ImageFormat::tga),
              3000u + (1u << 20) + 4000u + 125u + 1000u + 2 * 4u);
    // stb's PNG encoder: a filtered copy and its compressed output, about twice the image.
    EXPECT_EQ(renderMemoryBytes(sized(100, 10), ImageFormat::png), 9000u + 4000u + 125u + 1000u + 2 * 4u);
    // 8192 x 8192 cells: too many for a cover.
    EXPECT_EQ(renderMemoryBytes(sized(65535, 65535), ImageFormat::tga),
              4ull * 65535 * 65535 + (1u << 20) + (16u << 20) + (512u << 10));
}

TEST(RenderMemory, CountsTheSumsOfSamplesAndAdaptiveSamplingsLists) {
    const Scene scene = sized(2000, 1000);
    const auto one = renderMemoryBytes(scene, ImageFormat::tga);
    EXPECT_EQ(renderMemoryBytes(scene, ImageFormat::tga, {.gridSize = 1}), one);
    // 96 bytes a running sum (in double), for at most 1 Mi items at a time.
    EXPECT_EQ(renderMemoryBytes(scene, ImageFormat::tga, {.gridSize = 4}) - one, 96u << 20);
    // Adaptive: the sums, the refined copy (3 bytes a pixel) and the list (13 at most).
    EXPECT_EQ(renderMemoryBytes(scene, ImageFormat::tga, {.adaptive = true}) - one,
              (96u << 20) + 16u * 2000 * 1000);
}

TEST(RenderMemory, CountsTheScene) {
    Scene scene = sized(1, 1);
    const auto empty = renderMemoryBytes(scene, ImageFormat::tga);
    scene.spheres.resize(1000);
    // Without a tree (the next test counts it); robust's copy in double too, and the boxes of
    // two variants' covers (48 bytes a sphere).
    EXPECT_EQ(renderMemoryBytes(scene, ImageFormat::tga, {}, 0, Accel::none) - empty,
              1000 * (sizeof(Sphere) + sizeof(gpu::GpuSphere) + sizeof(gpu::GpuSphereF64)) + 2 * 48 * 1000);
}

TEST(RenderMemory, CountsTheTreeAndThePrimaryCellsOfTwoVariants) {
    Scene scene = sized(640, 480);
    scene.spheres.resize(7);  // below the crossover: auto builds no tree
    const auto few = renderMemoryBytes(scene, ImageFormat::tga);
    EXPECT_EQ(renderMemoryBytes(scene, ImageFormat::tga, {}, 0, Accel::none), few);
    // With a tree: 13 nodes of 16 bytes and their decoded boxes of 32 (the CPU twin's), the order (4 bytes a sphere) and two copies of the
    // boxes (48 bytes each); with the cells too, the table (the 80 x 60 heads and one more, and
    // every sphere in every cell at most) of 8 bytes an entry, 4800 counts, 7 spans of 16 bytes.
    // Without a tree the covers count the boxes (48 bytes each) instead.
    const std::uint64_t tree = 13 * (16 + 32) + 7 * 4 + 2 * 48 * 7 - 48 * 7;
    const std::uint64_t cells = (4801 + 7 * 4800) * 8 + 4 * 4800 + 7 * 16;
    EXPECT_EQ(renderMemoryBytes(scene, ImageFormat::tga, {}, 0, Accel::bvh) - few, 2 * tree);
    EXPECT_EQ(renderMemoryBytes(scene, ImageFormat::tga, {}, 0, Accel::cells) - few,
              2 * (tree + cells));
    // Two lights add their lists: 2 x 6 x 8 x 8 cells (7 spheres), every sphere in every cell
    // at most, twice (they are copied after the primary lists, which then count twice too);
    // their counts and fill marks, and a span for each light, sphere and face.
    scene.lights.resize(2);
    const std::uint64_t shadows = 2 * (769 + 7 * 768) * 8 + 2 * 4 * 768 + 2 * 6 * 7 * lightCellsSpanBytes;
    EXPECT_EQ(renderMemoryBytes(scene, ImageFormat::tga, {}, 0, Accel::cells) - few,
              2 * (tree + cells + (4801 + 7 * 4800) * 8 + shadows) +
                  2 * (sizeof(Light) + sizeof(gpu::GpuLight)));  // and the lights themselves
    scene.lights.clear();
    // The table stops at maxCellEntries, and an image whose heads alone exceed it gets none.
    scene.spheres.resize(70000);
    const auto many = renderMemoryBytes(scene, ImageFormat::tga, {}, 0, Accel::none);
    EXPECT_EQ(renderMemoryBytes(scene, ImageFormat::tga) - many,
              2 * ((139999 * (16 + 32) + 70000 * 4 + 48 * 70000) + (std::uint64_t(1) << 21) * 8 +
                   4 * 4800 + 70000 * 16));
    Scene huge = sized(65535, 65535);
    huge.spheres.resize(8);
    const auto plain = renderMemoryBytes(huge, ImageFormat::tga, {}, 0, Accel::none);
    EXPECT_EQ(renderMemoryBytes(huge, ImageFormat::tga) - plain, 2 * (15 * (16 + 32) + 8 * 4 + 48 * 8));
}

TEST(RenderMemory, RefusesMoreThanTheLimitNamingTheLineOfTheSize) {
    const Scene scene = sized(1000, 1000);
    const auto needed = renderMemoryBytes(scene, ImageFormat::tga);
    EXPECT_NO_THROW(checkRenderMemory(scene, ImageFormat::tga, needed));
    try {
        checkRenderMemory(scene, ImageFormat::tga, needed - 1);
        FAIL() << "accepted";
    } catch (const InputError& error) {
        EXPECT_EQ(std::string(error.what()),
                  "scene.txt:5: the 1000 x 1000 image needs about 8.8 MiB (" +
                      std::to_string(needed) + " bytes) to render and write as TGA, more than "
                      "--max-memory 8.8 MiB allows; render it smaller or raise --max-memory");
    }
}

TEST(RenderMemory, WritesSizesForPeople) {
    EXPECT_EQ(byteText(12), "12 bytes");
    EXPECT_EQ(byteText(1536), "1.5 KiB");
    EXPECT_EQ(byteText(640u << 10), "640 KiB");
    EXPECT_EQ(byteText(3ull << 40), "3.0 TiB");
    EXPECT_GT(physicalMemoryBytes(), 1u << 28);  // any machine that runs these tests
}

}  // namespace
}  // namespace rt
