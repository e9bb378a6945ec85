// Work items (rows, listed pixels) handed out one at a time from a shared counter, so a thread
// that draws cheap background rows takes more of them.
#pragma once

#include <atomic>
#include <cstdint>
#include <thread>
#include <vector>

namespace rt::cpu {

// Runs work(item) for every item on `threads` threads (this one among them); returns the sum
// of what the calls return (the rays they traced).
template <class Work>
std::uint64_t parallelFor(std::size_t items, unsigned threads, const Work& work) {
    std::atomic<std::size_t> next{0};
    std::vector<std::uint64_t> sums(std::max(1u, threads), 0);
    const auto worker = [&](unsigned thread) {
        std::uint64_t own = 0;  // on the thread's stack: no cache line shared with another
        for (std::size_t item = next++; item < items; item = next++) own += work(item);
        sums[thread] = own;
    };
    {
        std::vector<std::jthread> pool;
        for (unsigned i = 1; i < threads; ++i) pool.emplace_back(worker, i);
        worker(0);
    }
    std::uint64_t total = 0;
    for (const std::uint64_t s : sums) total += s;
    return total;
}

}  // namespace rt::cpu
