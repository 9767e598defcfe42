// Eqs 8-11 by exact enumeration over the feasible polygon of directions, and
// the max-margin problem by a barrier method (docs/algorithm.md, "Initial
// grasping force"): the fast solvers behind solveInitialGrasp.
#pragma once

#include <optional>

#include "grasp/InitialGraspSolver.h"
#include "grasp/PlaneGrasp.h"

namespace trigrasp::grasp {

/// A corner of the cones' polygon of directions (scaled lambda, unit).
struct Ray {
    Vec3 dir = Vec3::Zero();
    unsigned sides = 0;  ///< bit k: on wedge side k
};

struct Polygon {
    std::array<Ray, 30> rays{};
    int count = 0;
    Vec3 centre = Vec3::Zero();  ///< the corners' mean direction (inside when count >= 3)
};

/// The corners of {scaled lambda : g.wedge * lambda >= 0}.
Polygon feasiblePolygon(const PlaneGrasp& g);

/// The scaled lambda (unit Euclidean length) minimising eq 8 over |Fg|^2 in
/// the grasp cones, or nothing when the cones leave no direction.
std::optional<Vec3> solveEqualityExact(const PlaneGrasp& g, const Polygon& poly);

/// maxMargin on the plane form (g built with the grasp cone's mu) by the
/// barrier method: any grasp.
MaxMarginResult maxMarginBarrier(const PlaneGrasp& g);

/// The same by Newton on the optimality conditions with three (or two)
/// equal margins, from a start inside the polygon, when they certify the
/// optimum (multipliers of the right sign, margins smooth there).
std::optional<MaxMarginResult> maxMarginActive(const PlaneGrasp& g, const Vec3& start);

/// maxMarginActive from the polygon's centre, else the barrier method.
MaxMarginResult maxMarginFast(const PlaneGrasp& g, const Polygon& poly);

}  // namespace trigrasp::grasp
