// Beyond the paper (docs/algorithm.md section 7): the minimum internal force over
// the whole 3-D null space, min |N lambda| with fm_j + (N lambda)_j in each
// safety cone (convex form |f| - sqrt(1 + mu^2) f.n <= 0), by NLopt SLSQP.
// The reference the closed form is compared to.
#pragma once

#include "grasp/GraspTypes.h"

namespace trigrasp::grasp {

struct FullOptimumResult {
    bool converged = false;  ///< a feasible point was found (else the start is returned)
    Vec3 lambda = Vec3::Zero();
    Triple internalForce = zeroTriple();
    Triple finalForce = zeroTriple();
    double internalNorm = 0;       ///< |N lambda|
    double startInternalNorm = 0;  ///< |N lambda_start|, e.g. the closed form k |Fg|
    int evaluations = 0;
};

/// lambdaStart need not be feasible (the benchmark starts from lambda_initial
/// scaled by the largest manipulation force; the closed form k * lambda_initial
/// is feasible). converged is false when SLSQP ends outside a cone.
FullOptimumResult fullOptimum(const Triple& tips, const Triple& manipulationForce,
                              const Triple& normals, double mu, const Vec3& lambdaStart);

}  // namespace trigrasp::grasp
