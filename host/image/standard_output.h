// OUTPUT `-`: the image's bytes on standard output, for a pipe. Unlike a file they cannot be
// taken back, so a render that fails half-way may leave part of a streamed TGA in the pipe
// (the exit code says so). A reader that goes away gives one RuntimeError (EPIPE: main()
// ignores SIGPIPE), not a silent death.
#pragma once

#include "image/byte_sink.h"

namespace rt {

inline constexpr const char* standardOutputName = "<stdout>";

class StandardOutput : public ByteSink {
public:
    StandardOutput();  // refuses a terminal: an image is no text for it
    void write(std::span<const std::byte> bytes) override;
    void commit() override;  // flushed already; nothing is buffered here
};

}  // namespace rt
