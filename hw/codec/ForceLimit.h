// The force limit rule shared by host and simulator: a finger's force
// magnitude, computed from the binary32 components as sent, must not exceed
// its max_force (NaN or infinite never passes).
#pragma once

#include <array>
#include <cmath>

#include "hw/codec/Messages.h"

namespace trigrasp::hw {

/// |f| of finger 0..2 from the float components, in double.
inline double forceMagnitudeN(const Floats9& forcesN, int finger) {
    const double x = forcesN[3 * finger], y = forcesN[3 * finger + 1], z = forcesN[3 * finger + 2];
    return std::sqrt(x * x + y * y + z * z);
}

inline bool forceWithinLimit(const Floats9& forcesN, int finger, float maxForceN) {
    const double m = forceMagnitudeN(forcesN, finger);
    return std::isfinite(m) && m <= static_cast<double>(maxForceN);
}

/// The first finger (0..2) over its limit, or -1 when all three are within.
inline int firstFingerOverLimit(const Floats9& forcesN, const std::array<float, 3>& maxForceN) {
    for (int f = 0; f < 3; ++f)
        if (!forceWithinLimit(forcesN, f, maxForceN[f])) return f;
    return -1;
}

}  // namespace trigrasp::hw
