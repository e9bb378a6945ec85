#include "fma_ceiling.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <thread>
#include <vector>

#if defined(__x86_64__)
#include <immintrin.h>
#endif

namespace rt::bench {

namespace {

constexpr int chains = 10;            // enough to cover the FMA latency (4-5 cycles) on 2 ports
constexpr long iterations = 1 << 24;  // about 0.1 s a thread at a few G FMA/s

#if defined(__x86_64__)
// 8 lanes an instruction; the result is kept, so the compiler cannot drop the loop.
__attribute__((target("avx2,fma"))) float fmaLoopAvx2() {
    __m256 acc[chains];
    for (int c = 0; c < chains; ++c) acc[c] = _mm256_set1_ps(float(c) * 1e-3f);
    const __m256 m = _mm256_set1_ps(0.999999f), a = _mm256_set1_ps(1e-7f);
    for (long i = 0; i < iterations; ++i)
        for (int c = 0; c < chains; ++c) acc[c] = _mm256_fmadd_ps(acc[c], m, a);
    __m256 sum = acc[0];
    for (int c = 1; c < chains; ++c) sum = _mm256_add_ps(sum, acc[c]);
    alignas(32) float lanes[8];
    _mm256_store_ps(lanes, sum);
    return lanes[0];
}
#endif

// Anywhere else: scalar multiply-adds, which the compiler may or may not fuse.
float fmaLoopScalar() {
    float acc[chains];
    for (int c = 0; c < chains; ++c) acc[c] = float(c) * 1e-3f;
    for (long i = 0; i < iterations; ++i)
        for (int c = 0; c < chains; ++c) acc[c] = acc[c] * 0.999999f + 1e-7f;
    float sum = 0;
    for (const float v : acc) sum += v;
    return sum;
}

}  // namespace

FmaCeiling measureFmaCeiling(unsigned threads) {
    threads = std::max(1u, threads);
    bool wide = false;
#if defined(__x86_64__)
    wide = __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
#endif
    const auto loop = [wide] {
#if defined(__x86_64__)
        if (wide) return fmaLoopAvx2();
#endif
        return fmaLoopScalar();
    };
    std::atomic<float> sink{0};
    const auto start = std::chrono::steady_clock::now();
    {
        std::vector<std::jthread> pool;
        for (unsigned t = 0; t < threads; ++t) pool.emplace_back([&] { sink = sink + loop(); });
    }
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const double perLoop = double(iterations) * chains * (wide ? 8 : 1);
    return {.perSecond = perLoop * threads / seconds, .threads = threads,
            .kind = wide ? "AVX2 FMA, 8 lanes" : "scalar multiply-add"};
}

}  // namespace rt::bench
