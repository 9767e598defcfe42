#include "grasp/GraspTracker.h"

#include "grasp/GraspModel.h"
#include "grasp/InitialGraspSolver.h"
// The stage templates, compiled here so that update() inlines them and
// schedules across stage boundaries.
#include <cmath>

#include "grasp/DiagnosticsT.h"
#include "grasp/DisplacementT.h"
#include "grasp/ForceStagesT.h"
#include "grasp/ManipulationForceT.h"
#include "grasp/ScrewT.h"

namespace trigrasp::grasp {

GraspTracker::GraspTracker(const GraspSpec& spec) : spec_(spec) {
    const Triple normals = validatedNormals(spec);
    const Triple positions = contactPositions(spec);
    if (spec.initialGraspForce)
        initial_ = adoptInitialGrasp(positions, normals, spec.friction, *spec.initialGraspForce);
    else
        initial_ = solveInitialGrasp(positions, normals, spec.friction);
    for (int j = 0; j < 3; ++j) spec_.contacts[j].normalInward = normals[j];
    tipsInitial_ = positions;
    normalsInitial_ = normals;
    frame_ = makeFrameModel(spec_, normals, initial_);
    slipTolerance_ = frame_.slipTol;
}

namespace {

bool allFinite(const Triple& t) {
    bool ok = true;
    for (const Vec3& v : t)
        for (int i = 0; i < 3; ++i) ok &= std::isfinite(v[i]);
    return ok;
}

template <std::size_t N>
bool allFinite(const std::array<double, N>& a) {
    bool ok = true;
    for (double x : a) ok &= std::isfinite(x);
    return ok;
}

bool allFinite(const Triple& tips, const Wrench& wrench) {
    // A classification of each number, combined with & rather than &&: one
    // test at the end instead of 15 branches. No arithmetic, so the per-frame
    // path does no floating-point work the operation counter cannot see
    // (x - x sums took 60 fewer instructions but were uncounted).
    bool ok = allFinite(tips);
    for (int i = 0; i < 6; ++i) ok &= std::isfinite(wrench[i]);
    return ok;
}

void copyDisplacement(const DisplacementT<double>& d, const ScrewT<double>& sc, Displacement& out) {
    out.kind = d.kind;
    out.rotation = d.rotation;
    out.translation = sc.translation;
    out.hasAxis = d.hasAxis;
    out.axis = d.hasAxis ? d.axis : Vec3::Zero();
    out.angleRad = d.angle;
    out.translationAlongAxis = sc.pitch;
    out.hasAxisPoint = sc.hasAxisPoint;
    out.axisPoint = sc.hasAxisPoint ? sc.axisPoint : Vec3::Zero();
}

}  // namespace

void GraspTracker::update(const Triple& tipsNow, const Wrench& wrench, ForceSolution& out) const {
    if (!allFinite(tipsNow, wrench)) {
        out = ForceSolution{};
        out.failure = StepFailure::NoFiniteK;  // non-finite input: no k exists
        return;
    }
    DisplacementT<double> d;
    displacementT(frame_, tipsNow, d);
    // The forces and their margins first, then the display-only screw
    // parameters and rigidity residual, which do not depend on them: the
    // processor works on those while the margins' square roots and atan2
    // (the end of the forces' dependency chain) are still in flight. The
    // rotation axis comes before the margins, as the angle is the fourth lane
    // of their atan2.
    manipulationForceT<double>(tipsNow, d.body, d.len2, wrench.head<3>(), wrench.tail<3>(),
                               out.manipulationForce);
    graspForceT(frame_, d.body, d.rotation, out.graspForce, out.normals);
    internalForceT(frame_, out.manipulationForce, out.graspForce, out.normals, out);
    resolveCriticalTie(out.kLowerBounds, out.criticalFinger);
    rotationAxisT(d);
    diagnosticsT(frame_, out.manipulationForce, out.graspForce, out.k, out.normals, d,
                 out.marginsNewton.data(), out.marginsDegree.data());
    ScrewT<double> screw;
    screwParametersT(frame_, tipsNow, d, screw);
    copyDisplacement(d, screw, out.displacement);
    out.rigidityResidual = rigidityResidualT(frame_, d.len2);
    if (thinTriangleT(frame_, d.len2)) {
        // The fingertips lie on one line, where no force holds the object.
        // Nothing of the step is shown.
        out = ForceSolution{};
        out.failure = StepFailure::Degenerate;
        out.feasible = false;
        return;
    }
    // Finite input can still overflow: |fm|^2 past the double range (forces
    // above about 1e154 N), or |u x v|^2 (lengths to the fourth power) under
    // or over it. A NaN there would have been dropped by
    // the max that forms k and the step called feasible with k = 0. c2 holds
    // |fm|^2 and c0 |fg|^2 (c1 = fg.fm - ... stays below the larger of the
    // two), the margins k fg: with those and k finite, so is every number of
    // the step. (A non-finite fm gives a NaN c2.)
    if (!(allFinite(out.c0) & allFinite(out.c2) & allFinite(out.marginsNewton) &
          std::isfinite(out.k))) {
        out = ForceSolution{};
        out.failure = StepFailure::OutOfRange;
        out.feasible = false;
        return;
    }
    out.slip = !(out.rigidityResidual <= slipTolerance_);
    if (!initial_.feasible) {
        out.failure = StepFailure::NoFiniteK;  // no initial grasping force to scale
        out.failingFinger = initial_.worstContact;
    } else if (out.slip && out.failure == StepFailure::None) {
        out.failure = StepFailure::Slip;
        out.failingFinger = 0;
    }
    out.feasible = out.failure == StepFailure::None;
}

}  // namespace trigrasp::grasp
