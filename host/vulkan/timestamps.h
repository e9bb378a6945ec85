// GPU timestamps around the work of one submission: what raytrace-bench reports as the render
// time on the GPU backend, free of submission, waiting and readback.
#pragma once

#include "vulkan/context.h"

namespace rt::vulkan {

class Timestamps {
public:
    explicit Timestamps(const Context& context);

    // False where the compute queue has no timestamps (timestampValidBits 0).
    bool available() const { return validBits_ != 0; }
    void begin(const vk::raii::CommandBuffer& commands) const;  // resets the queries, too
    void end(const vk::raii::CommandBuffer& commands) const;
    double milliseconds() const;  // between begin and end, once the submission has finished

private:
    std::uint32_t validBits_;
    double nanosecondsPerTick_;
    vk::raii::QueryPool pool_;
};

}  // namespace rt::vulkan
