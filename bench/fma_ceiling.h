// The machine's ceiling for the bench's work: fused multiply-adds a second on every thread,
// measured by a loop that does nothing else (independent chains, so no chain waits for its
// last result). A ray-sphere test is about 9 such operations (bench/plot.py divides by that),
// so this bounds the sphere tests a second any code can reach on these cores.
#pragma once

namespace rt::bench {

struct FmaCeiling {
    double perSecond = 0;  // all threads together
    unsigned threads = 0;
    const char* kind = "";  // the instructions the loop used
};

FmaCeiling measureFmaCeiling(unsigned threads);

}  // namespace rt::bench
