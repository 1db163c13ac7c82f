// SPDX-License-Identifier: MIT
#pragma once

// The step kernel's lanes: a block of doubles (GCC's generic vectors) that the
// compiler lowers to the instruction set of the translation unit, SSE2,
// AVX2 or AVX-512. Included only by models/step_lanes.cpp, which is compiled
// once per instruction set.
//
// Same bytes on every instruction set: every operation here is an IEEE
// operation rounded once (+, -, *, /, sqrt, comparisons, bit moves), never
// fused (-ffp-contract=off, and the variants are built without FMA), and
// exp and log are Cephes' rational approximations evaluated in the order of
// Eigen's packet functions, which the reference kernel uses
// (models/step_reference.cpp). So each lane gives the reference's bits on
// the kernel's domain: finite positions, heights > 0, SINR >= 0. (NaN
// payloads, signed zeros in min/max and signalling NaNs may differ from
// Eigen's; the kernel never sees them.)
//
// Everything is in an unnamed namespace: the variants' functions must never
// be merged by the linker with another variant's (a test checks the objects
// define no weak symbols).

#include "models/channel.hpp"

#include <cstdint>
#include <numbers>

#if defined(__AVX512F__) || defined(__AVX2__) || defined(__SSE2__)
#include <immintrin.h>
#endif

namespace davn::models {
namespace {

// One register of the instruction set: wider generic vectors are split by
// GCC into pieces, and their comparisons into scalar code.
#if defined(__AVX512F__)
constexpr int lanes = 8;
#elif defined(__AVX2__)
constexpr int lanes = 4;
#else
constexpr int lanes = 2;
#endif
using RawD = double __attribute__((vector_size(lanes * sizeof(double))));
using RawI = std::int64_t __attribute__((vector_size(lanes * sizeof(double))));   // comparisons' masks
using RawU = std::uint64_t __attribute__((vector_size(lanes * sizeof(double))));  // bit fields

// A wrapper with internal linkage, so that the equation templates of
// models/channel.hpp and models/delay.hpp instantiated on it stay local to
// the variant.
struct V {
    RawD v;
    static V all(double x) {
        V r;
        for (int i = 0; i < lanes; ++i) r.v[i] = x;  // a broadcast (keeps -0.0)
        return r;
    }
    static V load(const double* p) {
        V r;
        __builtin_memcpy(&r.v, p, sizeof r.v);
        return r;
    }
    void store(double* p) const { __builtin_memcpy(p, &v, sizeof v); }
};
struct M {  // a lane mask: all bits set or clear
    RawI m;
};

inline V operator+(V a, V b) { return {a.v + b.v}; }
inline V operator-(V a, V b) { return {a.v - b.v}; }
inline V operator*(V a, V b) { return {a.v * b.v}; }
inline V operator/(V a, V b) { return {a.v / b.v}; }
inline V operator-(V a) { return {-a.v}; }
inline V operator+(V a, double b) { return {a.v + b}; }
inline V operator-(V a, double b) { return {a.v - b}; }
inline V operator*(V a, double b) { return {a.v * b}; }
inline V operator/(V a, double b) { return {a.v / b}; }
inline V operator+(double a, V b) { return {a + b.v}; }
inline V operator-(double a, V b) { return {a - b.v}; }
inline V operator*(double a, V b) { return {a * b.v}; }
inline V operator/(double a, V b) { return {a / b.v}; }
inline M operator<(V a, V b) { return {a.v < b.v}; }
inline M operator<=(V a, V b) { return {a.v <= b.v}; }
inline M operator>(V a, V b) { return {a.v > b.v}; }
inline M operator<(V a, double b) { return {a.v < b}; }
inline M operator<=(V a, double b) { return {a.v <= b}; }
inline M operator>(V a, double b) { return {a.v > b}; }
inline M operator==(V a, double b) { return {a.v == b}; }
inline M operator&&(M a, M b) { return {a.m & b.m}; }
inline M operator||(M a, M b) { return {a.m | b.m}; }
inline V select(M m, V a, V b) { return {m.m ? a.v : b.v}; }
// The smaller (larger) of a and b; equal to Eigen's pmin/pmax for numbers
// (they differ only on NaN and on signed zeros).
inline V min(V a, V b) { return {a.v < b.v ? a.v : b.v}; }
inline V max(V a, V b) { return {a.v > b.v ? a.v : b.v}; }

// A cast between vector types of one size keeps the bits.
inline RawU bits(V a) { return (RawU)a.v; }
inline V from_bits(RawU b) { return {(RawD)b}; }

// sqrt rounded once, as the instruction set's sqrtpd.
inline V sqrt(V a) {
    V r{};
#if defined(__AVX512F__)
    for (int i = 0; i < lanes; i += 8)
        _mm512_storeu_pd(reinterpret_cast<double*>(&r.v) + i, _mm512_sqrt_pd(_mm512_loadu_pd(reinterpret_cast<const double*>(&a.v) + i)));
#elif defined(__AVX2__)
    for (int i = 0; i < lanes; i += 4)
        _mm256_storeu_pd(reinterpret_cast<double*>(&r.v) + i, _mm256_sqrt_pd(_mm256_loadu_pd(reinterpret_cast<const double*>(&a.v) + i)));
#elif defined(__SSE2__)
    for (int i = 0; i < lanes; i += 2)
        _mm_storeu_pd(reinterpret_cast<double*>(&r.v) + i, _mm_sqrt_pd(_mm_loadu_pd(reinterpret_cast<const double*>(&a.v) + i)));
#else
    for (int i = 0; i < lanes; ++i) r.v[i] = __builtin_sqrt(a.v[i]);
#endif
    return r;
}

// An integer-valued double n (|n| < 2^51) as the low bits of a 64-bit lane:
// n + 1.5 * 2^52 holds n in its low 52 bits, two's complement.
constexpr double int_shift = 6755399441055744.0;  // 1.5 * 2^52

// floor for |a| < 2^51: round to nearest by adding and removing 1.5 * 2^52
// (both exact there), then step down where that rounded up.
inline V floor(V a) {
    const V r = (a + int_shift) - int_shift;
    return select(r > a, r - 1.0, r);
}

// 2^n for integer-valued n in [-1022, 1023], built in the exponent field.
inline V exp2_int(V n) {
    return from_bits((bits(n + int_shift) + 1023) << 52);
}

// a * 2^n, n integer-valued in [-2044, 2046]: in two halves, so that the
// first product is exact and only the second rounds. Eigen's pldexp takes
// four factors, also exact but the last: the same result.
inline V ldexp(V a, V n) {
    const V h = floor(n * 0.5);
    return (a * exp2_int(h)) * exp2_int(n - h);
}

// Cephes' exp: exp(x) = 2^n exp(g), x = g + n ln 2, exp(g) from a rational
// function of g^2. In Eigen's pexp_double's order.
inline V exp(V x0) {
    constexpr double log2e = 1.4426950408889634073599, c1 = 0.693145751953125, c2 = 1.42860682030941723212e-6;
    constexpr double p0 = 1.26177193074810590878e-4, p1 = 3.02994407707441961300e-2, p2 = 9.99999999999999999910e-1;
    constexpr double q0 = 3.00198505138664455042e-6, q1 = 2.52448340349684104192e-3, q2 = 2.27265548208155028766e-1,
                     q3 = 2.00000000000000000009e0;
    V x = max(min(x0, V::all(709.784)), V::all(-709.784));
    const V n = floor(log2e * x + 0.5);
    x = x - n * c1;
    x = x - n * c2;
    const V x2 = x * x;
    const V px = ((p0 * x2 + p1) * x2 + p2) * x;
    const V qx = ((q0 * x2 + q1) * x2 + q2) * x2 + q3;
    const V r = 2.0 * (px / (qx - px)) + 1.0;
    return max(ldexp(r, n), x0);
}

// Cephes' log: log(x) = e ln 2 + log(m), m in [sqrt(1/2), sqrt(2)), log(1 + f)
// = f - f^2 / 2 + f^3 P(f) / Q(f). In Eigen's plog_double's order. For x >=
// the smallest normal (the kernel takes log(1 + SINR)); 0, inf and NaN as log.
inline V log(V x0) {
    constexpr double sqrt_half = 0.70710678118654752440E0;
    constexpr double p0 = 1.01875663804580931796E-4, p1 = 4.97494994976747001425E-1, p2 = 4.70579119878881725854E0,
                     p3 = 1.44989225341610930846E1, p4 = 1.79368678507819816313E1, p5 = 7.70838733755885391666E0;
    constexpr double q1 = 1.12873587189167450590E1, q2 = 4.52279145837532221105E1, q3 = 8.29875266912776603211E1,
                     q4 = 7.11544750618563894466E1, q5 = 2.31251620126765340583E1;
    constexpr double ln2 = 0.693147180559945309417232121458176568;
    const V x = max(x0, V::all(0x1p-1022));
    // frexp: x = m 2^e, m in [0.5, 1): e from the exponent field, exactly.
    const RawU b = bits(x);
    const V e0 = from_bits(((b >> 52) & 0x7ff) | 0x4330000000000000) - (4503599627370496.0 + 1022.0);
    V m = from_bits((b & 0x800fffffffffffff) | 0x3fe0000000000000);
    const M low = m < sqrt_half;
    const V tmp = select(low, m, V::all(0.0));
    m = m - 1.0;
    const V e = e0 - select(low, V::all(1.0), V::all(0.0));
    m = m + tmp;
    const V x2 = m * m, x3 = x2 * m;
    V y = p0 * m + p1, y1 = p3 * m + p4;
    y = y * m + p2;
    y1 = y1 * m + p5;
    V num = y * x3 + y1;
    y = 1.0 * m + q1;
    y1 = q3 * m + q4;
    y = y * m + q2;
    y1 = y1 * m + q5;
    const V den = y * x3 + y1;
    num = num * x3;
    V r = -0.5 * x2 + num / den;
    r = e * ln2 + (m + r);
    const V nan = V::all(__builtin_nan(""));
    r = select(x0 == __builtin_inf(), x0, r);
    r = select(x0 < 0.0 || M{x0.v != x0.v}, nan, r);
    return select(x0 == 0.0, V::all(-__builtin_inf()), r);
}

} // namespace

// The equations' elementwise functions on lanes (models/channel.hpp).
template <> struct Ops<V> {
    static V exp(const V& x) { return models::exp(x); }
    static V log2(const V& x) { return models::log(x) * (1.0 / std::numbers::ln2); }
    static V atan2_deg(double y, const V& x);
    static V above(const V& x, double limit) { return select(x > limit, V::all(1.0), V::all(0.0)); }
};

} // namespace davn::models
