// The paper's own measure and the force-limited holding margin
// (docs/quality.md): the squeeze k* and the largest final fingertip force
// that hold the object at rest, per unit weight, by the tracker's own
// pipeline (safety cone sf mu0, as in the tracker).
#pragma once

#include "grasp/GraspTypes.h"
#include "quality/QualityTypes.h"

namespace trigrasp::quality {

/// SPEC in the task frame (the world at the initial pose), COM there too;
/// GRAVITY a non-zero acceleration (its direction is what counts);
/// WEIGHT the object's weight in newtons (> 0), for the margin only. Not
/// feasible (and no margin) when the contacts are collinear, the initial
/// grasp is infeasible or no k holds the object at rest. The margin is given
/// only when SPEC has force limits.
HoldingQuality holdingQuality(const grasp::GraspSpec& spec, const Vec3& com, const Vec3& gravity,
                              double weightNewton);

/// max over k >= KMIN of min_j LIMIT_j / |FM_j + k FG_j|: the factor by which
/// the load FM may grow with every finger within its limit (the squeeze
/// grows with it). Convex in k, found by golden-section search.
double holdingMargin(const grasp::Triple& fm, const grasp::Triple& fg, double kMin,
                     const std::array<double, 3>& limit);

}  // namespace trigrasp::quality
