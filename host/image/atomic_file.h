// Writes a file so that it either appears whole or not at all: the bytes go to a temporary
// file beside the target, which replaces the target only once everything is written and
// flushed. A failed or interrupted run leaves an existing file at the target untouched.
#pragma once

#include "image/byte_sink.h"

#include <cstddef>
#include <filesystem>
#include <span>

namespace rt {

class AtomicFile : public ByteSink {
public:
    explicit AtomicFile(std::filesystem::path target);  // creates the temporary file
    ~AtomicFile() override;                              // removes it unless committed
    AtomicFile(const AtomicFile&) = delete;
    AtomicFile& operator=(const AtomicFile&) = delete;

    void write(std::span<const std::byte> bytes) override;
    void commit() override;  // flush, close and rename over the target

    const std::filesystem::path& temporaryPath() const { return temporary_; }

private:
    [[noreturn]] void fail(const char* what);

    std::filesystem::path target_;
    std::filesystem::path temporary_;
    int fd_ = -1;
};

}  // namespace rt
