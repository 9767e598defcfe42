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
// two doubles. Selects by table and min/max, so no data-dependent branch.
#pragma once

#include <cmath>
#include <algorithm>
#include <cstdint>
#include <limits>

namespace trigrasp::grasp {

inline double fastAtan2(double y, double x) {
    // atan(k/8), k = 0..8, correctly rounded (checked against std::atan in the tests)
    static constexpr double kAtan[9] = {0.0,
                                        0.12435499454676144,
                                        0.24497866312686414,
                                        0.35877067027057225,
                                        0.4636476090008061,
                                        0.5585993153435624,
                                        0.6435011087932844,
                                        0.7188299996216245,
                                        0.7853981633974483};
    // octant o = 2 (|y| > |x|) + (x < 0): atan2 = off + sign atan t, off = 0, pi/2 or pi (as two doubles)
    static constexpr double kOffHi[4] = {0.0, 3.141592653589793, 1.5707963267948966, 1.5707963267948966};
    static constexpr double kOffLo[4] = {0.0, 1.2246467991473532e-16, 6.123233995736766e-17, 6.123233995736766e-17};
    static constexpr double kSign[4] = {1.0, -1.0, -1.0, 1.0};
    const double ax = std::fabs(x), ay = std::fabs(y);
    const int o = 2 * int(ay > ax) + int(std::signbit(x));
    // std::min (std::max) keeps its first argument when the second is NaN:
    // num carries a NaN in y, den one in x, so t is NaN if either is
    const double num = std::min(ay, ax), den = std::max(ax, ay);
    const double t = num / std::max(den, std::numeric_limits<double>::min());  // both zero: t = 0
    const int k = int(std::min(1.0, t) * 8 + 0.5);  // a NaN t picks k = 8; u stays NaN
    const double c = k * 0.125;
    const double u = (t - c) / (1 + t * c);
    const double z = u * u, z2 = z * z, z4 = z2 * z2;
    const double p = (-1.0 / 3 + z * (1.0 / 5)) + z2 * (-1.0 / 7 + z * (1.0 / 9)) + z4 * (-1.0 / 11 + z * (1.0 / 13));
    const double a = kAtan[k] + (u + (u * z) * p);
    return std::copysign((kOffHi[o] + kSign[o] * a) + kOffLo[o], y);
}

}  // namespace trigrasp::grasp
