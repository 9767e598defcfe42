#include <Eigen/Cholesky>
#include <Eigen/Geometry>
#include <nlopt.hpp>
#include <sstream>

#include "grasp/InitialGraspSolver.h"

namespace trigrasp::grasp {
namespace {

double objectiveCb(unsigned, const double* x, double* g, void* data) {
    const auto& p = *static_cast<const InitialGraspProblem*>(data);
    Vec3 grad;
    const double v = p.objective(Vec3(x[0], x[1], x[2]), g ? &grad : nullptr);
    if (g)
        for (int i = 0; i < 3; ++i) g[i] = grad[i];
    return v;
}

void inequalityCb(unsigned, double* out, unsigned, const double* x, double* g, void* data) {
    const auto& p = *static_cast<const InitialGraspProblem*>(data);
    double c[7];
    Eigen::Matrix<double, 7, 3> grad;
    p.constraints(Vec3(x[0], x[1], x[2]), c, g ? &grad : nullptr);
    for (int i = 0; i < 6; ++i) {
        out[i] = c[i];
        if (g)
            for (int k = 0; k < 3; ++k) g[3 * i + k] = grad(i, k);
    }
}

double equalityCb(unsigned, const double* x, double* g, void* data) {
    const auto& p = *static_cast<const InitialGraspProblem*>(data);
    double c[7];
    Eigen::Matrix<double, 7, 3> grad;
    p.constraints(Vec3(x[0], x[1], x[2]), c, g ? &grad : nullptr);
    if (g)
        for (int k = 0; k < 3; ++k) g[k] = grad(6, k);
    return c[6];
}

// Forces here have |Fg| = 1, so these are relative: a candidate counts as
// feasible when its constraints hold to 1e-10 and every normal component is
// positive (then it is strictly inside the wider safety cone).
constexpr double kFeasTol = 1e-10;

bool feasible(const InitialGraspProblem& p, const Vec3& lambda) {
    double c[7];
    p.constraints(lambda, c, nullptr);
    for (int j = 0; j < 3; ++j)
        if (!(c[j] <= kFeasTol) || !(-c[3 + j] > kFeasTol)) return false;
    return std::abs(c[6]) <= kFeasTol;
}

Vec3 normalised(const NullBasis& n, const Vec3& lambda) { return lambda / (n * lambda).norm(); }

Vec3 runSlsqp(const InitialGraspProblem& p, Vec3 start) {
    nlopt::opt opt(nlopt::LD_SLSQP, 3);
    opt.set_min_objective(objectiveCb, const_cast<InitialGraspProblem*>(&p));
    opt.add_inequality_mconstraint(inequalityCb, const_cast<InitialGraspProblem*>(&p),
                                   std::vector<double>(6, 1e-14));
    opt.add_equality_constraint(equalityCb, const_cast<InitialGraspProblem*>(&p), 1e-14);
    opt.set_xtol_rel(1e-12);
    opt.set_ftol_abs(1e-16);
    opt.set_maxeval(500);
    std::vector<double> x{start.x(), start.y(), start.z()};
    double value = 0;
    try {
        opt.optimize(x, value);
    } catch (const std::exception&) {
        // stopped early (round-off limited): x is the last iterate, checked below
    }
    return Vec3(x[0], x[1], x[2]);
}

}  // namespace

InitialGrasp solveInitialGraspNlopt(const Triple& positions, const Triple& normals,
                                    const Friction& friction) {
    const double muG = friction.safetyFactor * friction.safetyFactor * friction.mu0;
    const NullBasis basis = nullBasis(positions);
    // SLSQP works on lambda scaled by the basis' column lengths (the edge
    // lengths): every grasp, 1 mm or 1 km, is then the same problem in
    // numbers of order 1. Unscaled, lambda ~ 1/L and SLSQP's first
    // quasi-Newton steps were scale-dependent: it stopped early, round-off
    // limited, on grasps of 100 m that it solved when scaled by 0.01.
    const Vec3 columns = basis.colwise().norm().transpose();
    InitialGraspProblem p{basis * columns.cwiseInverse().asDiagonal(), normals, 1 + muG * muG};
    const MaxMarginResult mm = maxMarginNlopt(positions, normals, muG);
    InitialGrasp r;
    r.maxMargin = mm.margin;
    if (!(mm.margin > 0)) {
        r.reason = infeasibleInitialGraspReason(mm, muG, positions, normals, r.worstContact);
        return r;
    }
    const Vec3 centre = normalised(p.basis, columns.cwiseProduct(mm.lambda));
    Vec3 best = centre;
    double bestValue = p.objective(centre, nullptr);
    const double spread = 0.3 * centre.norm();
    const Vec3 starts[] = {centre, centre + spread * Vec3::UnitX(), centre + spread * Vec3::UnitY(),
                           centre + spread * Vec3::UnitZ(),
                           centre - spread * Vec3::Ones() / std::sqrt(3.0)};
    auto tryFrom = [&](const Vec3& s) {
        const Vec3 lambda = runSlsqp(p, normalised(p.basis, s));
        if (!lambda.allFinite() || !feasible(p, lambda)) return false;
        const double v = p.objective(lambda, nullptr);
        if (!(v < bestValue)) return false;
        bestValue = v;
        best = lambda;
        return true;
    };
    for (const Vec3& s : starts) tryFrom(s);
    // SLSQP can still stop short of the optimum (round-off limited, with a
    // stale quasi-Newton matrix): a fresh run from the best point goes on
    // while it improves.
    for (int round = 0; round < 8; ++round)
        if (!tryFrom(best)) break;
    r.feasible = true;
    r.lambda = normalised(basis, best.cwiseQuotient(columns));
    r.graspForce = internalForces(basis, r.lambda);
    r.objective = equalityObjective(r.graspForce);
    return r;
}

}  // namespace trigrasp::grasp
