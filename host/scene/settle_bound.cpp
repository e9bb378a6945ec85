#include "scene/settle_bound.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace rt {

template <class Real>
unsigned bouncesToSettle(const SceneBuffersOf<Real>& buffers) {
    constexpr int digits = std::numeric_limits<Real>::digits;  // 24 or 53
    // Twice the relative rounding of one product in Real, so that the bound holds with this
    // loop's own rounding in double too.
    const double slack = 1 + std::ldexp(1.0, 2 - digits);
    const double halfUlp = std::ldexp(1.0, -9 - digits);  // half an ulp of 2^-9 in Real
    double reflection = 0;
    for (const auto& m : buffers.materials) reflection = std::max(reflection, std::abs(double(m.reflection)));
    const glm::vec3& bound = buffers.remainingBound;
    double remaining = std::max({double(bound.x), double(bound.y), double(bound.z)}) * slack;
    if (!(remaining < halfUlp) && !(reflection * slack < 1)) return buffers.maxBounces;
    for (unsigned bounces = 1; bounces < buffers.maxBounces; ++bounces) {
        remaining *= reflection * slack;  // coef * remainingBound after this bounce, rounded up
        if (remaining < halfUlp) return bounces;
    }
    return buffers.maxBounces;
}

template unsigned bouncesToSettle<float>(const SceneBuffersOf<float>&);
template unsigned bouncesToSettle<double>(const SceneBuffersOf<double>&);

}  // namespace rt
