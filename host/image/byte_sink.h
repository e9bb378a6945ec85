// Where an image's bytes go: a file that appears whole (AtomicFile) or standard output
// (StandardOutput, for OUTPUT `-`). The TGA and PNG writers write to either.
#pragma once

#include <cstddef>
#include <span>

namespace rt {

class ByteSink {
public:
    virtual ~ByteSink() = default;
    virtual void write(std::span<const std::byte> bytes) = 0;  // all of them, or throws
    virtual void commit() = 0;  // the image is complete: make it visible
};

}  // namespace rt
