// atan2 for the per-frame diagnostics (rotation angle, cone margins in
// degrees), inline and nearly branch-free so that the three margins of a
// frame overlap in the pipeline instead of being three library calls.
// Accuracy: within 2 ulp of the correctly rounded value over the whole
// plane, signed zeros and quadrants as std::atan2 (tests/grasp check this
// against std::atan2); NaN in, NaN out. Infinite arguments are not
// supported (the tracker rejects non-finite input before any stage runs).
//
// Method: reduce to the octant, t = min(|y|, |x|) / max(|y|, |x|) in
// [0, 1]; c = k/32 nearest to t; atan t = atan c + atan u with
// u = (t - c) / (1 + t c), |u| <= 1/64, whose odd Taylor series to u^9 is
// exact to 1e-18 relative (evaluated in Estrin's scheme, short dependency
// chains); then off + sign atan t for the octant, with pi/2 and pi held as
// two doubles. c is found by rounding 32t with the 2^52 trick and u is
// formed from 32t, which keeps int conversions and a scaling off the longest
// dependency chain. Selects by table and min/max, so no data-dependent
// branch. (t used to be num / max(den, DBL_MIN), which turned
// atan2(1e-310, 2e-310) into atan(0.0045); finding k by comparing num with
// den (2i - 1)/16, without the first division, measured no faster and took
// 100 more instructions per update.)
// fastAtan2x4 evaluates four of them (the tracker's three degree margins and
// rotation angle) in two SSE2 registers, with the same operations and so the
// same values (tested bit for bit in tst_grasp_lanes).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace trigrasp::grasp {

namespace fastatan {
// atan(k/32), k = 0..32, correctly rounded (checked against std::atan in the tests)
inline constexpr double kAtan[33] = {0.0,
                                     0.031239833430268277,
                                     0.06241880999595735,
                                     0.09347678115858947,
                                     0.12435499454676144,
                                     0.15499674192394097,
                                     0.18534794999569476,
                                     0.21535769969773805,
                                     0.24497866312686414,
                                     0.2741674511196588,
                                     0.3028848683749714,
                                     0.3310960767041321,
                                     0.35877067027057225,
                                     0.38588266939807375,
                                     0.4124104415973873,
                                     0.43833655985795783,
                                     0.4636476090008061,
                                     0.48833395105640554,
                                     0.5123894603107377,
                                     0.5358112379604637,
                                     0.5585993153435624,
                                     0.5807563535676704,
                                     0.6022873461349642,
                                     0.6231993299340659,
                                     0.6435011087932844,
                                     0.6632029927060933,
                                     0.6823165548747481,
                                     0.7008544078844502,
                                     0.7188299996216245,
                                     0.7362574289814281,
                                     0.7531512809621944,
                                     0.7695264804056583,
                                     0.7853981633974483};
inline constexpr double kPi = 3.141592653589793, kPiLo = 1.2246467991473532e-16;
inline constexpr double kHalfPi = 1.5707963267948966, kHalfPiLo = 6.123233995736766e-17;
inline constexpr double kRound =
    0x1p52;  ///< (x + 2^52) - 2^52 is x rounded to an integer, 0 <= x < 2^52
}  // namespace fastatan

inline double fastAtan2(double y, double x) {
    using namespace fastatan;
    // octant o = 2 (|y| > |x|) + (x < 0): atan2 = off + sign atan t, off = 0, pi/2 or pi (as two
    // doubles)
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
    const double t = ((num == 0.0) & (den == 0.0)) ? 0.0 : q;
    // c = k/32 nearest to t, kept as c32 = 32c = round(32t) (adding and
    // taking away 2^52 rounds to an integer): u = (t - c)/(1 + t c) =
    // (32t - c32)/(32 + t c32), the same value, as the factor 32 is exact
    const double t32 = t * 32;
    const double c32 = (t32 + kRound) - kRound;
    const int k = int(std::min(32.0, c32));  // a NaN t picks k = 32; u stays NaN
    const double u = (t32 - c32) / (32 + t * c32);
    const double z = u * u, z2 = z * z;
    const double p = (-1.0 / 3 + z * (1.0 / 5)) + z2 * (-1.0 / 7 + z * (1.0 / 9));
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
    const __m128d n32 = _mm_set1_pd(32.0), round = _mm_set1_pd(kRound);
    const __m128d zero = _mm_setzero_pd();
    const __m128d bothZero = _mm_and_pd(_mm_cmpeq_pd(num, zero), _mm_cmpeq_pd(den, zero));
    const __m128d t = _mm_andnot_pd(bothZero, _mm_div_pd(num, den));  // 0/0: 0
    const __m128d t32 = _mm_mul_pd(t, n32);
    const __m128d c32 = _mm_sub_pd(_mm_add_pd(t32, round), round);
    const __m128i k = _mm_cvttpd_epi32(_mm_min_pd(c32, n32));  // std::min(32.0, c32)
    const __m128d u = _mm_div_pd(_mm_sub_pd(t32, c32), _mm_add_pd(n32, _mm_mul_pd(t, c32)));
    const __m128d z = _mm_mul_pd(u, u), z2 = _mm_mul_pd(z, z);
    auto lin = [&](double a, double b) {
        return _mm_add_pd(_mm_set1_pd(a), _mm_mul_pd(z, _mm_set1_pd(b)));
    };
    const __m128d p = _mm_add_pd(lin(-1.0 / 3, 1.0 / 5), _mm_mul_pd(z2, lin(-1.0 / 7, 1.0 / 9)));
    const __m128d table = _mm_loadh_pd(_mm_load_sd(&kAtan[_mm_cvtsi128_si32(k)]),
                                       &kAtan[_mm_cvtsi128_si32(_mm_shuffle_epi32(k, 1))]);
    const __m128d a = _mm_add_pd(table, _mm_add_pd(u, _mm_mul_pd(_mm_mul_pd(u, z), p)));
    // octants: (0, +), (x < 0: pi, -), (steep: pi/2, -), (steep, x < 0: pi/2, +)
    auto pick = [&](double half, double full) {
        return _mm_or_pd(_mm_and_pd(steep, _mm_set1_pd(half)),
                         _mm_andnot_pd(steep, _mm_and_pd(xneg, _mm_set1_pd(full))));
    };
    const __m128d sa =
        _mm_xor_pd(a, _mm_and_pd(_mm_xor_pd(steep, xneg), signBit));  // exactly -a or a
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
