#include "image/write_image.h"

#include "base/errors.h"
#include "image/atomic_file.h"
#include "image/png.h"
#include "image/tga.h"

#include <algorithm>
#include <cctype>
#include <string>

namespace rt {

ImageFormat imageFormatFor(const std::filesystem::path& path) {
    std::string extension = path.extension().string();
    std::ranges::transform(extension, extension.begin(),
                           [](unsigned char c) { return char(std::tolower(c)); });
    if (extension == ".tga") return ImageFormat::tga;
    if (extension == ".png") return ImageFormat::png;
    throw InputError(path.string() + ": unknown image format '" + path.extension().string() +
                     "' (write .tga or .png)");
}

bool isStandardOutput(const std::filesystem::path& path) { return path == "-"; }

ImageFormat outputFormat(const std::filesystem::path& output, std::optional<ImageFormat> asked) {
    if (isStandardOutput(output)) {
        if (!asked)
            throw InputError("OUTPUT - writes to standard output: say which format with "
                             "--format tga or --format png");
        return *asked;
    }
    const ImageFormat format = imageFormatFor(output);
    if (asked && *asked != format)
        throw InputError(output.string() + ": --format " +
                         (*asked == ImageFormat::tga ? "tga" : "png") +
                         " disagrees with the file's extension");
    return format;
}

void checkImageFits(ImageFormat format, int width, int height) {
    if (format == ImageFormat::png)
        checkPngFits(width, height);
    else
        tgaHeader(width, height);
}

void writeImage(const Image& image, ImageFormat format, ByteSink& file) {
    if (format == ImageFormat::png)
        writePng(image, file);
    else
        writeTga(image, file);
}

void writeImage(const Image& image, const std::filesystem::path& path) {
    const ImageFormat format = imageFormatFor(path);
    AtomicFile file(path);
    writeImage(image, format, file);
    file.commit();
}

}  // namespace rt
