#include "image/png.h"

#include "base/errors.h"
#include "image/byte_sink.h"

#include <stb_image_write.h>

#include <climits>
#include <exception>
#include <string>

namespace rt {

namespace {

struct WriteContext {
    ByteSink* file;
    std::exception_ptr error;
};

extern "C" void writeChunk(void* context, void* data, int size) {
    auto* write = static_cast<WriteContext*>(context);
    if (write->error) return;
    try {
        write->file->write(std::span(static_cast<const std::byte*>(data), std::size_t(size)));
    } catch (...) {
        write->error = std::current_exception();  // no exception may cross stb's C code
    }
}

}  // namespace

void checkPngFits(int width, int height) {
    // Half of INT_MAX leaves room for stb's own buffers, which grow past the pixel bytes.
    if (3LL * width * height > INT_MAX / 2)
        throw InputError("PNG output is limited to " + std::to_string(INT_MAX / 6) +
                         " pixels (stb_image_write); write a .tga file for larger images");
}

void writePng(const Image& image, ByteSink& file) {
    checkPngFits(image.width, image.height);
    // PNG stores the top row first; ours is the bottom one, so start at the last row and
    // step backwards.
    const int stride = 3 * image.width;
    const auto* top = reinterpret_cast<const unsigned char*>(&image.at(0, image.height - 1));
    WriteContext context{&file, nullptr};
    const int ok =
        stbi_write_png_to_func(writeChunk, &context, image.width, image.height, 3, top, -stride);
    if (context.error) std::rethrow_exception(context.error);
    if (!ok) throw RuntimeError("stb_image_write could not encode the PNG");
}

}  // namespace rt
