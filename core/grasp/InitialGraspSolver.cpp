#include "grasp/InitialGraspSolver.h"

#include <Eigen/Cholesky>
#include <Eigen/Geometry>
#include <cmath>

#include "grasp/EqualityExact.h"

namespace trigrasp::grasp {

// Why, in words that hold for this grasp: internal forces lie in the contact
// plane, so a cone whose axis leaves the plane by more than its half-angle
// holds none, whatever the other contacts do (named first, as the cause);
// otherwise the directions the three cones allow do not meet.
Text infeasibleInitialGraspReason(const MaxMarginResult& mm, double muG, const Triple& positions,
                                  const Triple& normals, int& finger) {
    const Vec3 plane =
        (positions[1] - positions[0]).cross(positions[2] - positions[0]).normalized();
    const double halfDeg = std::atan(muG) * 180 / M_PI;
    int steepest = 0;
    double steepestDeg = -1;
    for (int j = 0; j < 3; ++j) {
        const double out =
            std::asin(std::min(1.0, std::abs(plane.dot(normals[j].normalized())))) * 180 / M_PI;
        if (out > steepestDeg) {
            steepestDeg = out;
            steepest = j;
        }
    }
    //: The grasp cones are the friction cones narrowed twice by the safety factor sf (sf^2*mu0 is a
    //: formula).
    const Text none(TG_TEXT("trigrasp::grasp",
                            "no internal force lies inside all three grasp cones (sf^2*mu0 = %1)"),
                    {formatSignificant(muG)});
    finger = steepestDeg > halfDeg ? steepest + 1 : mm.worstContact;
    if (steepestDeg > halfDeg)
        return Text(TG_TEXT("trigrasp::grasp",
                            "%1; finger %2: its cone axis leaves the contact plane by %3 degrees, "
                            "more than the cone half-angle of %4 degrees, and internal forces "
                            "lie in that plane"),
                    {none, std::to_string(steepest + 1), formatSignificant(steepestDeg),
                     formatSignificant(halfDeg)});
    return Text(
        TG_TEXT("trigrasp::grasp",
                "%1; finger %2 fails worst (best margin %3 per unit normal force): every "
                "cone axis is within its half-angle (%4 degrees) of the contact plane (at "
                "most %5 degrees out of it), but no squeeze along the lines between the "
                "contacts points into all three cones at once"),
        {none, std::to_string(mm.worstContact), formatSignificant(mm.margins[mm.worstContact - 1]),
         formatSignificant(halfDeg), formatSignificant(steepestDeg)});
}

InitialGrasp solveInitialGrasp(const Triple& positions, const Triple& normals,
                               const Friction& friction) {
    const double muG = friction.safetyFactor * friction.safetyFactor * friction.mu0;
    const PlaneGrasp plane = planeGrasp(positions, normals, muG);
    const Polygon poly = feasiblePolygon(plane);
    // Without three corners the cones share no open set of directions: the
    // grasp is infeasible (or feasible only at round-off level), which the
    // reference solver words and decides, naming its worst contact.
    if (poly.count < 3) return solveInitialGraspNlopt(positions, normals, friction);
    const MaxMarginResult mm = maxMarginFast(plane, poly);
    InitialGrasp r;
    r.maxMargin = mm.margin;
    if (!(mm.margin > 0)) return solveInitialGraspNlopt(positions, normals, friction);
    const std::optional<Vec3> best = solveEqualityExact(plane, poly);
    // A positive margin means the cones share an open set of directions, so
    // the polygon has corners; only a margin at round-off level could leave
    // it empty, and the reference solver then decides.
    if (!best) return solveInitialGraspNlopt(positions, normals, friction);
    r.feasible = true;
    r.lambda = unscaledUnitLambda(plane, *best);
    r.graspForce = internalForces(plane.basis, r.lambda);
    r.objective = equalityObjective(r.graspForce);
    return r;
}

InitialGrasp adoptInitialGrasp(const Triple& positions, const Triple& normals,
                               const Friction& friction, const Triple& fg) {
    double size = 0, reach = 0;
    Vec3 force = Vec3::Zero(), moment = Vec3::Zero();
    for (int j = 0; j < 3; ++j) {
        if (!fg[j].allFinite())
            throw InputError(Text(TG_TEXT("trigrasp::grasp", "%1: expected finite numbers"),
                                  {"initial_grasp_force[" + std::to_string(j) + "]"}));
        size += fg[j].norm();
        reach += positions[j].norm() * fg[j].norm();
        force += fg[j];
        moment += positions[j].cross(fg[j]);
    }
    if (!(size > 0))
        throw InputError(Text(
            TG_TEXT("trigrasp::grasp", "%1: expected a non-zero internal force, got all zeros"),
            {std::string("initial_grasp_force")}));
    // Equilibrium to the precision of typed numbers (about 10 significant
    // digits): residuals relative to the sums of the magnitudes that cancel.
    constexpr double kEquilibriumTol = 1e-9;
    if (force.norm() > kEquilibriumTol * size ||
        moment.norm() > kEquilibriumTol * std::max(reach, 1e-300)) {
        //: W Fg = 0 is a formula (the grasp matrix times the grasping force); N m is newton metres.
        throw InputError(
            Text(TG_TEXT("trigrasp::grasp",
                         "%1: expected an internal force (W Fg = 0), got net force %2 N "
                         "and net moment %3 N m"),
                 {std::string("initial_grasp_force"), formatSignificant(force.norm()),
                  formatSignificant(moment.norm())}));
    }
    const double mu = friction.safetyFactor * friction.mu0, m = 1 + mu * mu;
    for (int j = 0; j < 3; ++j) {
        const double fn = fg[j].dot(normals[j]);
        if (!(fn > 0) || !(fg[j].squaredNorm() - m * fn * fn < 0)) {
            throw InputError(Text(
                TG_TEXT("trigrasp::grasp",
                        "%1: expected a force strictly inside the safety cone "
                        "(sf*mu0 = %2) of contact %3, got margin %4 N"),
                {"initial_grasp_force[" + std::to_string(j) + "]", formatSignificant(mu),
                 std::to_string(j + 1), formatSignificant(coneMargin(fg[j], normals[j], mu))}));
        }
    }
    const NullBasis n = nullBasis(positions);
    Eigen::Matrix<double, 9, 1> stacked;
    stacked << fg[0], fg[1], fg[2];
    InitialGrasp r;
    r.lambda = (n.transpose() * n).ldlt().solve(n.transpose() * stacked);
    r.graspForce = fg;
    r.objective = equalityObjective(fg);
    r.feasible = true;
    r.maxMargin = maxMargin(positions, normals, friction.safetyFactor * mu).margin;
    return r;
}

}  // namespace trigrasp::grasp
