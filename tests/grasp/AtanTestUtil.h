// What the atan2 suites share: the distance of two doubles in units in the
// last place, and the random arguments they draw.
#pragma once

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <random>
#include <utility>

namespace trigrasp::grasp::test {

/// The doubles as integers in the order of their values (-0 and +0 adjacent).
inline int64_t ordered(double d) {
    int64_t i;
    std::memcpy(&i, &d, sizeof i);
    return i < 0 ? std::numeric_limits<int64_t>::min() - i : i;
}

inline int64_t ulps(double a, double b) { return std::abs(ordered(a) - ordered(b)); }

/// Argument pair i of a random atan2 sample: magnitudes from 1e-30 to 1e30
/// in every quadrant; every fourth pair near a diagonal (octant edge), every
/// fourth near a point of fastAtan2's table (y/x close to k/32).
inline std::pair<double, double> atan2Arguments(std::mt19937& g, int i) {
    std::uniform_real_distribution<double> u(-1, 1), e(-30, 30);
    double y = u(g) * std::pow(10.0, e(g)), x = u(g) * std::pow(10.0, e(g));
    if (i % 4 == 1) x = y * (1 + 1e-3 * u(g));
    if (i % 4 == 2) y = x * (0.03125 * int(33 * std::abs(u(g))) + 1e-9 * u(g));
    return {y, x};
}

}  // namespace trigrasp::grasp::test
