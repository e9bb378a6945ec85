// How much memory a render needs, so that one that cannot fit is refused before it starts
// (exit 2) rather than failing or being killed half-way. Kept in one small function, to change
// with how images are rendered and written.
#pragma once

#include "image/write_image.h"
#include "scene/scene.h"
#include "render/supersampling.h"
#include "scene/prepare.h"

#include <cstdint>
#include <string>

namespace rt {

// The bytes held at once at the peak of a render: the band as rendered (with adaptive sampling's
// row of margin on each side, and the band cut out of it), the whole image a PNG is gathered
// into, the writer's buffers (stb's PNG encoder filters and compresses a copy of the whole
// image; TGA goes out in 1 MiB chunks), a GPU tile of mapped readback memory, the band's flags
// (a byte a pixel), the scene as written and as buffers, and where `accel` gives it a tree (and
// primary rays' lists), those of the two variants a plan may prepare; with more than one sample
// a pixel,
// the GPU's running sums (96 bytes an item in double, at most 1 Mi items); with adaptive
// sampling, the copy of the band it refines and its list of pixels (at most 13 bytes a pixel:
// every pixel refined). Not counted: the list of
// pixels that method auto traces again in double (4 bytes for each pixel float leaves
// uncertain: at most 4 bytes a pixel, in a scene made to defeat float).
// bandRows: the rows of a band (host/render/band_render.h), 0 for the whole image in one. A TGA goes
// out band by band, so only the band is held; a PNG is gathered whole for its encoder.
std::uint64_t renderMemoryBytes(const Scene& scene, ImageFormat format, const Sampling& sampling = {},
                                int bandRows = 0, Accel accel = Accel::automatic);

// This machine's physical memory: the default limit, since a render beyond it could only swap
// or be killed.
std::uint64_t physicalMemoryBytes();

// Throws InputError "file:line: the W x H image needs about N GiB ..., more than ... allows".
void checkRenderMemory(const Scene& scene, ImageFormat format, std::uint64_t limit,
                       const Sampling& sampling = {}, int bandRows = 0,
                       Accel accel = Accel::automatic);

std::string byteText(std::uint64_t bytes);  // "1.5 GiB", "640 KiB", "12 bytes"

}  // namespace rt
