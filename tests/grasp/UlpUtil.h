// Distance of two doubles in units in the last place, for the atan2 tests.
#pragma once

#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <limits>

namespace trigrasp::grasp::test {

/// The doubles as integers in the order of their values (-0 and +0 adjacent).
inline int64_t ordered(double d) {
    int64_t i;
    std::memcpy(&i, &d, sizeof i);
    return i < 0 ? std::numeric_limits<int64_t>::min() - i : i;
}

inline int64_t ulps(double a, double b) { return std::abs(ordered(a) - ordered(b)); }

}  // namespace trigrasp::grasp::test
