// SPDX-License-Identifier: MIT
#pragma once

// The one SplitMix64 of davn (Steele, Lea, Flood 2014; Vigna's
// splitmix64.c), and the one mapping of 64 random bits to [0, 1). Both are
// spelled out so that a seed gives the same numbers with every compiler and
// standard library: no std:: distribution is used anywhere.

#include <cstdint>

namespace davn {

// The splitmix64 output function: a bijection on 64-bit words.
constexpr std::uint64_t splitmix64_mix(std::uint64_t z) noexcept {
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
}

class SplitMix64 {
public:
    explicit constexpr SplitMix64(std::uint64_t state) noexcept : m_state(state) {}
    constexpr std::uint64_t next() noexcept {
        m_state += 0x9E3779B97F4A7C15ull;
        return splitmix64_mix(m_state);
    }

private:
    std::uint64_t m_state;
};

// The top 53 bits as a double in [0, 1): (x >> 11) * 2^-53.
constexpr double unit_interval(std::uint64_t x) noexcept {
    return static_cast<double>(x >> 11) * 0x1.0p-53;
}

} // namespace davn
