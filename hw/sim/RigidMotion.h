// Scripted rigid motions of the grasped object in the simulator: the
// fingertips follow worldNow = R(t) (p - c) + c + d(t), c their centroid.
#pragma once

#include <optional>
#include <string>

#include "hw/codec/Messages.h"

namespace trigrasp::hw::sim {

enum class MotionKind {
    None,  ///< fingertips stay on their commanded targets
    Lift,  ///< up 20 mm and back, along +z
    Sway,  ///< +-10 mm along x
    Turn,  ///< +-10 degrees about the vertical through the centroid
};

struct RigidMotion {
    MotionKind kind = MotionKind::None;
    double periodS = 4.0;

    /// Parses none|lift|sway|turn; nullopt for anything else.
    static std::optional<MotionKind> parse(const std::string& name);

    /// The fingertips at elapsed time t (s) after the grasp started at tipsStart.
    Floats9 apply(const Floats9& tipsStart, double tS) const;
};

}  // namespace trigrasp::hw::sim
