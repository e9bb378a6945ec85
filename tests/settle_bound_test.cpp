// bouncesToSettle (host/scene/settle_bound.h) against what it rests on: below its remainder a
// colour's byte cannot move, and the coefficient after that many bounces is below it.
#include "scene/settle_bound.h"

#include "cpu/sampling.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

namespace rt {
namespace {

template <class Real>
SceneBuffersOf<Real> buffersWith(std::initializer_list<double> reflections, glm::vec3 remainingBound) {
    SceneBuffersOf<Real> buffers;
    for (double r : reflections) buffers.materials.push_back({.reflection = Real(r)});
    buffers.remainingBound = remainingBound;
    buffers.maxBounces = RT_MAX_BOUNCES;
    return buffers;
}

// What settled() asks of each channel: toByte(colour) == toByte(colour + remaining).
template <class Real>
bool settledChannel(Real colour, Real remaining) {
    const Real upper = colour + remaining;
    return cpu::toByte(colour) == cpu::toByte(upper);
}

// The lemma: a remainder below half an ulp of 2^-9 moves no byte, for colours at every byte
// boundary (the floats either side of k / 255 and of where c * 255 rounds to k), near 2^-9 and
// at random; one ulp of 2^-9 more can move a byte (so the bound is not loose by a binade).
template <class Real>
void expectRemainderMovesNoByte() {
    constexpr int digits = std::numeric_limits<Real>::digits;
    const Real below = std::nextafter(Real(std::ldexp(1.0, -9 - digits)), Real(0));
    std::vector<Real> colours;
    for (int k = 1; k <= 256; ++k) {
        Real c = Real(k) / Real(255);
        for (int step = 0; step < 4; ++step) c = std::nextafter(c, Real(0));
        for (int step = 0; step < 8; ++step, c = std::nextafter(c, Real(2))) colours.push_back(c);
    }
    for (Real c = Real(std::ldexp(1.0, -9)), step = 0; step < 8; ++step, c = std::nextafter(c, Real(0)))
        colours.push_back(c);
    std::mt19937 random(7);
    std::uniform_real_distribution<double> anywhere(-1.0, 3.0);
    for (int i = 0; i < 100000; ++i) colours.push_back(Real(anywhere(random)));
    for (Real c : colours) EXPECT_TRUE(settledChannel(c, below)) << c;
    bool moved = false;
    const Real ulp = Real(std::ldexp(1.0, 1 - 9 - digits)) * 64;  // 64 ulps of 2^-9
    for (int k = 1; k <= 255 && !moved; ++k) moved = !settledChannel(std::nextafter(Real(k) / Real(255), Real(0)), ulp);
    EXPECT_TRUE(moved);
}

TEST(SettleBound, BelowHalfAnUlpOfTwoToTheMinusNineNoByteMoves) {
    expectRemainderMovesNoByte<float>();
    expectRemainderMovesNoByte<double>();
}

// After the bound's bounces the coefficient (rounded up at each product, as the kernel's can
// round) times the remainder is below the lemma's threshold; one bounce fewer it is not.
template <class Real>
void expectTightBound(double reflection, float remaining) {
    const auto buffers = buffersWith<Real>({0.25, reflection}, glm::vec3(remaining, remaining / 2, 0));
    const unsigned bounces = bouncesToSettle(buffers);
    constexpr int digits = std::numeric_limits<Real>::digits;
    const double halfUlp = std::ldexp(1.0, -9 - digits);
    const double r = double(Real(reflection));
    EXPECT_LT(std::pow(r, bounces) * remaining, halfUlp) << reflection;
    EXPECT_GE(std::pow(r, bounces - 1) * remaining, halfUlp * 0.999) << reflection;
}

TEST(SettleBound, TheCoefficientFallsBelowTheThresholdWithinTheBound) {
    for (double reflection : {0.5, 0.9, 0.99}) {
        expectTightBound<float>(reflection, 4.0f);
        expectTightBound<double>(reflection, 4.0f);
    }
    // Halving a remainder of 4 = 2^2 falls below 2^-33 (float's threshold) after 36 bounces.
    EXPECT_EQ(bouncesToSettle(buffersWith<float>({0.5}, glm::vec3(4.0f))), 36u);
}

TEST(SettleBound, NothingReflectsOrEverythingDoes) {
    EXPECT_EQ(bouncesToSettle(buffersWith<float>({0, 0}, glm::vec3(2.0f))), 1u);
    EXPECT_EQ(bouncesToSettle(buffersWith<float>({0.5, 1}, glm::vec3(INFINITY))), RT_MAX_BOUNCES);
    EXPECT_EQ(bouncesToSettle(buffersWith<double>({1.5}, glm::vec3(INFINITY))), RT_MAX_BOUNCES);
}

}  // namespace
}  // namespace rt
