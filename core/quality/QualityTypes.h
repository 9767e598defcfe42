// The value types of the grasp-quality measures (docs/quality.md): three
// point contacts with Coulomb friction, their linearised cones, and what one
// evaluation gives. Plain data; no Qt.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <optional>

#include "grasp/GraspTypes.h"

namespace trigrasp::quality {

using grasp::Vec3;
using Wrench6 = Eigen::Matrix<double, 6, 1>;

/// The friction cone is linearised with this many edges (docs/quality.md).
inline constexpr int kMinEdges = 4, kMaxEdges = 64, kDefaultEdges = 8;

/// A hull whose largest ball about the origin is smaller than this (the
/// wrenches are of order 1: unit normal forces, torques divided by the
/// characteristic length) does not contain the origin strictly: epsilon = 0,
/// not force-closure. Round-off of a 6-D hull of such points is ~1e-15.
inline constexpr double kForceClosureTolerance = 1e-9;

/// What the wrench-space measures need: contacts and centre of mass in one
/// frame (the object frame), the physical friction coefficient mu0 and the
/// length the torques are divided by.
struct WrenchGrasp {
    std::array<grasp::Contact, 3> contacts;  ///< inward normals, normalised on use
    Vec3 centerOfMass = Vec3::Zero();
    double mu = 0.6;                    ///< physical cone mu0 (no safety factor)
    double characteristicLength = 1.0;  ///< metres, > 0
    int edges = kDefaultEdges;          ///< kMinEdges..kMaxEdges
};

/// Every wrench-space measure of one grasp (docs/quality.md).
struct WrenchQuality {
    bool forceClosure = false;
    double epsilonL1 = 0.0;    ///< Ferrari-Canny, sum of normal forces <= 1
    double epsilonLinf = 0.0;  ///< Ferrari-Canny, each normal force 1
    double gwsVolume = 0.0;    ///< 6-D volume of the L1 hull
    double sigmaMin = 0.0;     ///< smallest singular value of the scaled grasp matrix
    double isotropy = 0.0;     ///< sigma_min / sigma_max
    std::array<Vec3, 3> firstEdgeTangent{Vec3::Zero(), Vec3::Zero(), Vec3::Zero()};
};

/// Which wrench-space parts to compute (the L-infinity hull has m^3 points).
struct MeasureSet {
    bool epsilonL1 = true;
    bool epsilonLinf = true;
    bool volume = true;
    bool gramian = true;  ///< sigma_min and isotropy
};

/// The paper's measure and the holding margin, per unit weight (docs/quality.md).
struct HoldingQuality {
    bool feasible = false;  ///< the initial grasp and the step at rest are feasible
    double kPerWeight = 0.0;
    double maxForcePerWeight = 0.0;  ///< largest final fingertip force / weight
    std::optional<double> margin;    ///< with force limits: weight factor still held
};

}  // namespace trigrasp::quality
