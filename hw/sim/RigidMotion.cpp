#include "hw/sim/RigidMotion.h"

#include <cmath>
#include <numbers>

namespace trigrasp::hw::sim {

std::optional<MotionKind> RigidMotion::parse(const std::string& name) {
    if (name == "none") return MotionKind::None;
    if (name == "lift") return MotionKind::Lift;
    if (name == "sway") return MotionKind::Sway;
    if (name == "turn") return MotionKind::Turn;
    return std::nullopt;
}

Floats9 RigidMotion::apply(const Floats9& start, double tS) const {
    const double phase = 2.0 * std::numbers::pi * tS / periodS;
    double dx = 0, dz = 0, angle = 0;
    switch (kind) {
        case MotionKind::None:
            return start;
        case MotionKind::Lift:
            dz = 0.010 * (1.0 - std::cos(phase));
            break;
        case MotionKind::Sway:
            dx = 0.010 * std::sin(phase);
            break;
        case MotionKind::Turn:
            angle = (10.0 * std::numbers::pi / 180.0) * std::sin(phase);
            break;
    }
    double cx = 0, cy = 0;
    for (int f = 0; f < 3; ++f) {
        cx += start[3 * f] / 3.0;
        cy += start[3 * f + 1] / 3.0;
    }
    const double c = std::cos(angle), s = std::sin(angle);
    Floats9 out{};
    for (int f = 0; f < 3; ++f) {
        const double x = start[3 * f] - cx, y = start[3 * f + 1] - cy;
        out[3 * f] = static_cast<float>(c * x - s * y + cx + dx);
        out[3 * f + 1] = static_cast<float>(s * x + c * y + cy);
        out[3 * f + 2] = static_cast<float>(start[3 * f + 2] + dz);
    }
    return out;
}

}  // namespace trigrasp::hw::sim
