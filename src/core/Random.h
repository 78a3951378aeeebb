// Deterministic random numbers (SplitMix64): the same seed gives the same sequence on every machine.
#pragma once

#include "core/Types.h"

#include <cmath>
#include <cstdint>

namespace grit
{

class Random
{
public:
    explicit Random(std::uint64_t seed = 0x9e3779b97f4a7c15ull) : mState(seed) {}
    std::uint64_t Next()
    {
        std::uint64_t z = (mState += 0x9e3779b97f4a7c15ull);
        z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
        z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
        return z ^ (z >> 31);
    }
    /// Uniform in [0, 1).
    Real Uniform() { return Real(Next() >> 11) * (1.0 / 9007199254740992.0); }
    /// Uniform in [a, b).
    Real Uniform(Real a, Real b) { return a + (b - a) * Uniform(); }
    /// Standard normal (Box-Muller, one value per call).
    Real Normal()
    {
        const Real u1 = 1.0 - Uniform(), u2 = Uniform();
        return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * kPi * u2);
    }
    std::uint64_t State() const { return mState; }
    void SetState(std::uint64_t s) { mState = s; }

private:
    std::uint64_t mState;
};

} // namespace grit
