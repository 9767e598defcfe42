// The once-per-grasp initial grasping force (docs/algorithm.md, "Initial
// grasping force"): feasibility by the convex max-margin problem, then eqs
// 8-11 by exact enumeration over the cones' polygon of directions, or a
// user-given force validated. The NLopt SLSQP solver it replaced stays as
// the reference (tests, benchmarks).
#pragma once

#include "grasp/GraspModel.h"

namespace trigrasp::grasp {

/// Eqs 8-11 over lambda, with the gradients NLopt is given (public so tests
/// can check them against finite differences).
struct InitialGraspProblem {
    NullBasis basis;
    Triple normals;
    double coneM = 0;  ///< 1 + mu_g^2, grasp cone

    double objective(const Vec3& lambda, Vec3* grad) const;
    /// 7 values <= 0 / == 0: cone_j as |fg_j| - sqrt(coneM) fg_j.n_j (3), -fg_j.n_j (3),
    /// |N lambda|^2 - 1 (last, equality).
    void constraints(const Vec3& lambda, double out[7], Eigen::Matrix<double, 7, 3>* grad) const;
};

struct MaxMarginResult {
    double margin = 0;  ///< optimum of min_j (mu_g fn_j - |ft_j|) with sum fn_j = 1
    Vec3 lambda = Vec3::Zero();
    std::array<double, 3> margins{};
    int worstContact = 0;  ///< 1..3, the contact with the smallest margin at the optimum
};

/// The max-margin problem by a log-barrier method (normals of unit length).
MaxMarginResult maxMargin(const Triple& positions, const Triple& normals, double muGrasp);
/// The same by NLopt SLSQP in epigraph form: the reference.
MaxMarginResult maxMarginNlopt(const Triple& positions, const Triple& normals, double muGrasp);

/// Solves the initial grasp; never throws for an infeasible grasp (feasible = false, reason).
InitialGrasp solveInitialGrasp(const Triple& positions, const Triple& normals,
                               const Friction& friction);
/// The same by NLopt SLSQP from five starts (the reference the fast solver
/// is tested against, and its benchmark baseline).
InitialGrasp solveInitialGraspNlopt(const Triple& positions, const Triple& normals,
                                    const Friction& friction);

/// Why no initial grasp exists, in words that hold for this grasp. FINGER
/// is set to the finger the reason names (1..3), the one the banner and the
/// results name too.
Text infeasibleInitialGraspReason(const MaxMarginResult& mm, double muGrasp,
                                  const Triple& positions, const Triple& normals, int& finger);

/// Validates a user-given initial grasping force (InputError naming
/// initial_grasp_force when not in equilibrium or not strictly inside the
/// safety cone) and finds lambda from N lambda = Fg.
InitialGrasp adoptInitialGrasp(const Triple& positions, const Triple& normals,
                               const Friction& friction, const Triple& graspForce);

}  // namespace trigrasp::grasp
