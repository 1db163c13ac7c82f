// SPDX-License-Identifier: MIT
#pragma once

// Random streams with a fixed, documented derivation (docs/MODEL.md, D7).
// Engines and the mapping to [0,1) are spelled out here so that the same
// seed gives the same numbers with every compiler and standard library;
// no std:: distribution is used anywhere.

#include "common/random.hpp"

#include <cstddef>
#include <cstdint>

namespace davn::models {

using davn::splitmix64_mix;
using davn::SplitMix64;

// xoshiro256** 1.0 (Blackman, Vigna 2018), state filled with four
// consecutive splitmix64 outputs as its authors recommend.
class Xoshiro256ss {
public:
    explicit constexpr Xoshiro256ss(std::uint64_t seed) noexcept {
        SplitMix64 sm(seed);
        for (auto& w : m_s) w = sm.next();
    }
    constexpr std::uint64_t next() noexcept {
        const std::uint64_t result = rotl(m_s[1] * 5, 7) * 9;
        const std::uint64_t t = m_s[1] << 17;
        m_s[2] ^= m_s[0];
        m_s[3] ^= m_s[1];
        m_s[1] ^= m_s[2];
        m_s[0] ^= m_s[3];
        m_s[2] ^= t;
        m_s[3] = rotl(m_s[3], 45);
        return result;
    }
    // Uniform on [0,1): the top 53 bits, (x >> 11) * 2^-53.
    constexpr double next_double() noexcept {
        return unit_interval(next());
    }

private:
    static constexpr std::uint64_t rotl(std::uint64_t x, int k) noexcept {
        return (x << k) | (x >> (64 - k));
    }
    std::uint64_t m_s[4]{};
};

// The stream of UAV `uav` (0-based) for a dataset seed: xoshiro256** seeded
// with splitmix64_mix(seed ^ splitmix64_mix(uav + 1)). It depends on nothing
// but (seed, uav), so changing one UAV's parameters or the UAV count leaves
// the other UAVs' streams unchanged.
constexpr std::uint64_t uav_stream_seed(std::uint64_t seed, std::size_t uav) noexcept {
    return splitmix64_mix(seed ^ splitmix64_mix(static_cast<std::uint64_t>(uav) + 1));
}
constexpr Xoshiro256ss uav_stream(std::uint64_t seed, std::size_t uav) noexcept {
    return Xoshiro256ss(uav_stream_seed(seed, uav));
}

} // namespace davn::models
