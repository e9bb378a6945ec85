// Work items (rows, listed pixels) handed out one at a time from a shared counter, so a thread
// that draws cheap background rows takes more of them.
#pragma once

#include "cpu/ray_count.h"

#include <atomic>
#include <cstdint>
#include <thread>
#include <vector>

namespace rt::cpu {

// What the items traced: the sum of what the calls return (their primary rays), and every ray
// they traced, as ray_count.h counts them.
struct RaysTraced {
    std::uint64_t primary = 0;
    std::uint64_t all = 0;
};

// Runs work(item) for every item on `threads` threads (this one among them).
template <class Work>
RaysTraced parallelFor(std::size_t items, unsigned threads, const Work& work) {
    std::atomic<std::size_t> next{0};
    std::vector<RaysTraced> sums(std::max(1u, threads));
    const auto worker = [&](unsigned thread) {
        const std::uint64_t before = raysTraced;
        std::uint64_t own = 0;  // on the thread's stack: no cache line shared with another
        for (std::size_t item = next++; item < items; item = next++) own += work(item);
        sums[thread] = {own, raysTraced - before};
    };
    {
        std::vector<std::jthread> pool;
        for (unsigned i = 1; i < threads; ++i) pool.emplace_back(worker, i);
        worker(0);
    }
    RaysTraced total;
    for (const RaysTraced& s : sums) {
        total.primary += s.primary;
        total.all += s.all;
    }
    return total;
}

}  // namespace rt::cpu
