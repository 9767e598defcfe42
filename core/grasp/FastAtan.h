// atan2 for the per-frame diagnostics (rotation angle, cone margins in
// degrees), inline and nearly branch-free so that the three margins of a
// frame overlap in the pipeline instead of being three library calls.
// Accuracy: within 2 ulp of the correctly rounded value over the whole
// plane, signed zeros and quadrants as std::atan2 (tests/grasp check this
// against std::atan2); NaN in, NaN out. Infinite arguments are not
// supported (the tracker rejects non-finite input before any stage runs).
//
// Method: reduce to the octant, t = min(|y|, |x|) / max(|y|, |x|) in
// [0, 1]; c = k/8 nearest to t; atan t = atan c + atan u with
// u = (t - c) / (1 + t c), |u| <= 1/16, whose odd Taylor series to u^13 is
// exact to 1e-18 relative (evaluated in Estrin's scheme, short dependency
// chains); then off + sign atan t for the octant, with pi/2 and pi held as
// two doubles. c is found by rounding 8t with the 2^52 trick and u is
// formed from 8t, which keeps int conversions and a scaling off the longest
// dependency chain. Selects by table and min/max, so no data-dependent
// branch. (t used to be num / max(den, DBL_MIN), which turned
// atan2(1e-310, 2e-310) into atan(0.0045); finding k by comparing num with
// den (2i - 1)/16, without the first division, measured no faster and took
// 100 more instructions per update.)
// fastAtan2x4 evaluates four of them (the tracker's three degree margins and
// rotation angle) in two SSE2 registers, with the same operations and so the
// same values (tested bit for bit in tst_grasp_lanes).
#pragma once

#include <cmath>
#include <algorithm>
#include <cstdint>
#include <limits>
#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace trigrasp::grasp {

namespace fastatan {
// atan(k/8), k = 0..8, correctly rounded (checked against std::atan in the tests)
inline constexpr double kAtan[9] = {0.0,
                                    0.12435499454676144,
                                    0.24497866312686414,
                                    0.35877067027057225,
                                    0.4636476090008061,
                                    0.5585993153435624,
                                    0.6435011087932844,
                                    0.7188299996216245,
                                    0.7853981633974483};
inline constexpr double kPi = 3.141592653589793, kPiLo = 1.2246467991473532e-16;
inline constexpr double kHalfPi = 1.5707963267948966, kHalfPiLo = 6.123233995736766e-17;
inline constexpr double kRound = 0x1p52;  ///< (x + 2^52) - 2^52 is x rounded to an integer, 0 <= x < 2^52
}  // namespace fastatan

inline double fastAtan2(double y, double x) {
    using namespace fastatan;
    // octant o = 2 (|y| > |x|) + (x < 0): atan2 = off + sign atan t, off = 0, pi/2 or pi (as two doubles)
    static constexpr double kOffHi[4] = {0.0, kPi, kHalfPi, kHalfPi};
    static constexpr double kOffLo[4] = {0.0, kPiLo, kHalfPiLo, kHalfPiLo};
    static constexpr double kSign[4] = {1.0, -1.0, -1.0, 1.0};
    const double ax = std::fabs(x), ay = std::fabs(y);
    const int o = 2 * int(ay > ax) + int(std::signbit(x));
    // std::min (std::max) keeps its first argument when the second is NaN:
    // num carries a NaN in y, den one in x, so u is NaN if either is
    const double num = std::min(ay, ax), den = std::max(ax, ay);
    // IEEE division is correctly rounded for subnormal arguments too; both
    // zero (0/0) gives t = 0, a NaN beside a zero stays NaN
    const double q = num / den;
    const double t = (num == 0.0) & (den == 0.0) ? 0.0 : q;
    // c = k/8 nearest to t, kept as c8 = 8c = round(8t) (adding and taking
    // away 2^52 rounds to an integer): u = (t - c)/(1 + t c) =
    // (8t - c8)/(8 + t c8), the same value, as the factor 8 is exact
    const double t8 = t * 8;
    const double c8 = (t8 + kRound) - kRound;
    const int k = int(std::min(8.0, c8));  // a NaN t picks k = 8; u stays NaN
    const double u = (t8 - c8) / (8 + t * c8);
    const double z = u * u, z2 = z * z, z4 = z2 * z2;
    const double p = (-1.0 / 3 + z * (1.0 / 5)) + z2 * (-1.0 / 7 + z * (1.0 / 9)) + z4 * (-1.0 / 11 + z * (1.0 / 13));
    const double a = kAtan[k] + (u + (u * z) * p);
    return std::copysign((kOffHi[o] + kSign[o] * a) + kOffLo[o], y);
}

/// Four atan2 at once, r[i] = atan2(y[i], x[i]): the tracker's three degree
/// margins and rotation angle. For a generic scalar, lane by lane.
template <class S>
void fastAtan2x4(const S y[4], const S x[4], S r[4]) {
    for (int i = 0; i < 4; ++i) r[i] = fastAtan2(y[i], x[i]);
}

#if defined(__SSE2__)
namespace fastatan {
/// fastAtan2 on the two lanes of an SSE2 register: the same operations in
/// the same order, with the octant's offset and sign taken by masks instead
/// of tables. minpd/maxpd return their second operand when either is NaN,
/// so the operands are ordered to keep std::min/std::max's NaN behaviour.
inline __m128d atan2Pair(__m128d y, __m128d x) {
    const __m128d signBit = _mm_set1_pd(-0.0);
    const __m128d ax = _mm_andnot_pd(signBit, x), ay = _mm_andnot_pd(signBit, y);
    const __m128d steep = _mm_cmpgt_pd(ay, ax);  // |y| > |x|
    // x's sign bit spread over its lane: the high dword's sign, shifted and copied
    const __m128d xneg = _mm_castsi128_pd(
        _mm_shuffle_epi32(_mm_srai_epi32(_mm_castpd_si128(x), 31), _MM_SHUFFLE(3, 3, 1, 1)));
    const __m128d num = _mm_min_pd(ax, ay);  // std::min(ay, ax)
    const __m128d den = _mm_max_pd(ay, ax);  // std::max(ax, ay)
    const __m128d eight = _mm_set1_pd(8.0), round = _mm_set1_pd(kRound);
    const __m128d zero = _mm_setzero_pd();
    const __m128d bothZero = _mm_and_pd(_mm_cmpeq_pd(num, zero), _mm_cmpeq_pd(den, zero));
    const __m128d t = _mm_andnot_pd(bothZero, _mm_div_pd(num, den));  // 0/0: 0
    const __m128d t8 = _mm_mul_pd(t, eight);
    const __m128d c8 = _mm_sub_pd(_mm_add_pd(t8, round), round);
    const __m128i k = _mm_cvttpd_epi32(_mm_min_pd(c8, eight));  // std::min(8.0, c8)
    const __m128d u = _mm_div_pd(_mm_sub_pd(t8, c8), _mm_add_pd(eight, _mm_mul_pd(t, c8)));
    const __m128d z = _mm_mul_pd(u, u), z2 = _mm_mul_pd(z, z), z4 = _mm_mul_pd(z2, z2);
    auto lin = [&](double a, double b) { return _mm_add_pd(_mm_set1_pd(a), _mm_mul_pd(z, _mm_set1_pd(b))); };
    const __m128d p = _mm_add_pd(_mm_add_pd(lin(-1.0 / 3, 1.0 / 5), _mm_mul_pd(z2, lin(-1.0 / 7, 1.0 / 9))),
                                 _mm_mul_pd(z4, lin(-1.0 / 11, 1.0 / 13)));
    const __m128d table = _mm_loadh_pd(_mm_load_sd(&kAtan[_mm_cvtsi128_si32(k)]),
                                       &kAtan[_mm_cvtsi128_si32(_mm_shuffle_epi32(k, 1))]);
    const __m128d a = _mm_add_pd(table, _mm_add_pd(u, _mm_mul_pd(_mm_mul_pd(u, z), p)));
    // octants: (0, +), (x < 0: pi, -), (steep: pi/2, -), (steep, x < 0: pi/2, +)
    auto pick = [&](double half, double full) {
        return _mm_or_pd(_mm_and_pd(steep, _mm_set1_pd(half)), _mm_andnot_pd(steep, _mm_and_pd(xneg, _mm_set1_pd(full))));
    };
    const __m128d sa = _mm_xor_pd(a, _mm_and_pd(_mm_xor_pd(steep, xneg), signBit));  // exactly -a or a
    const __m128d r = _mm_add_pd(_mm_add_pd(pick(kHalfPi, kPi), sa), pick(kHalfPiLo, kPiLo));
    return _mm_or_pd(_mm_andnot_pd(signBit, r), _mm_and_pd(signBit, y));  // std::copysign(r, y)
}
}  // namespace fastatan

/// Two SSE2 registers of fastAtan2; the same values bit for bit (tested).
/// The lanes are packed from (and unpacked to) registers, not through
/// memory, so no wide load waits on two narrow stores.
inline void fastAtan2x4(const double y[4], const double x[4], double r[4]) {
    const __m128d lo = fastatan::atan2Pair(_mm_set_pd(y[1], y[0]), _mm_set_pd(x[1], x[0]));
    const __m128d hi = fastatan::atan2Pair(_mm_set_pd(y[3], y[2]), _mm_set_pd(x[3], x[2]));
    r[0] = _mm_cvtsd_f64(lo);
    r[1] = _mm_cvtsd_f64(_mm_unpackhi_pd(lo, lo));
    r[2] = _mm_cvtsd_f64(hi);
    r[3] = _mm_cvtsd_f64(_mm_unpackhi_pd(hi, hi));
}
#endif

}  // namespace trigrasp::grasp
