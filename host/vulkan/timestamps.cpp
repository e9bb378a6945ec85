#include "vulkan/timestamps.h"

#include "base/errors.h"

namespace rt::vulkan {

namespace {

std::uint32_t timestampBits(const Context& context) {
    return context.physicalDevice.getQueueFamilyProperties()[context.queueFamily].timestampValidBits;
}

vk::raii::QueryPool createPool(const Context& context, bool available) {
    if (!available) return vk::raii::QueryPool(nullptr);
    return vk::raii::QueryPool(context.device, vk::QueryPoolCreateInfo{
                                                   .queryType = vk::QueryType::eTimestamp,
                                                   .queryCount = 2,
                                               });
}

}  // namespace

Timestamps::Timestamps(const Context& context)
    : validBits_(timestampBits(context)),
      nanosecondsPerTick_(context.physicalDevice.getProperties().limits.timestampPeriod),
      pool_(createPool(context, available())) {}

void Timestamps::begin(const vk::raii::CommandBuffer& commands) const {
    if (!available()) return;
    commands.resetQueryPool(*pool_, 0, 2);
    commands.writeTimestamp(vk::PipelineStageFlagBits::eTopOfPipe, *pool_, 0);
}

void Timestamps::end(const vk::raii::CommandBuffer& commands) const {
    if (!available()) return;
    commands.writeTimestamp(vk::PipelineStageFlagBits::eBottomOfPipe, *pool_, 1);
}

double Timestamps::milliseconds() const {
    if (!available()) return 0;
    const auto [result, ticks] = pool_.getResults<std::uint64_t>(
        0, 2, 2 * sizeof(std::uint64_t), sizeof(std::uint64_t),
        vk::QueryResultFlagBits::e64 | vk::QueryResultFlagBits::eWait);
    if (result != vk::Result::eSuccess) throw RuntimeError("reading the GPU timestamps failed");
    const std::uint64_t mask = validBits_ >= 64 ? ~std::uint64_t(0) : (std::uint64_t(1) << validBits_) - 1;
    const std::uint64_t elapsed = ((ticks[1] & mask) - (ticks[0] & mask)) & mask;
    return double(elapsed) * nanosecondsPerTick_ * 1e-6;
}

}  // namespace rt::vulkan
