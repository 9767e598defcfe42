#include "hw/teleop/TeleopLoop.h"

#include "hw/codec/ForceLimit.h"

#include <QCoreApplication>
#include <cmath>
#include <limits>

namespace trigrasp::hw {

Floats9 toFloats(const grasp::Triple& t) {
    Floats9 f{};
    for (int j = 0; j < 3; ++j)
        for (int k = 0; k < 3; ++k) f[3 * j + k] = static_cast<float>(t[j][k]);
    return f;
}

grasp::Triple toTriple(const Floats9& f) {
    grasp::Triple t;
    for (int j = 0; j < 3; ++j) t[j] = grasp::Vec3(f[3 * j], f[3 * j + 1], f[3 * j + 2]);
    return t;
}

TeleopLoop::TeleopLoop(const grasp::GraspSpec& spec, const TeleopLoad& load)
    : tracker_(spec), load_(load), drivenTips_(toFloats(tracker_.tipsInitial())) {
    // Until the hand reports its limits, the scene's (or none: +inf).
    for (int j = 0; j < 3; ++j)
        maxForceN_[j] = spec.maxForceNewton ? static_cast<float>((*spec.maxForceNewton)[j])
                                            : std::numeric_limits<float>::infinity();
}

void TeleopLoop::setDrivenDisplacement(const Eigen::Isometry3d& driven) {
    grasp::Triple moved;
    for (int j = 0; j < 3; ++j) moved[j] = driven * tracker_.tipsInitial()[j];
    drivenTips_ = toFloats(moved);
}

Floats9 TeleopLoop::approachTargets() const { return toFloats(tracker_.tipsInitial()); }

void TeleopLoop::onConnected(const std::array<float, 3>& handMaxForceN) {
    for (int j = 0; j < 3; ++j) maxForceN_[j] = std::min(maxForceN_[j], handMaxForceN[j]);
}

Verdict TeleopLoop::compute(const Telemetry& t, Command& out) {
    for (int j = 0; j < 3; ++j) tipsNow_[j] = grasp::Vec3(t.tipsM[3 * j], t.tipsM[3 * j + 1], t.tipsM[3 * j + 2]);
    // The weight's moment follows the object: use the last step's displacement.
    const grasp::Wrench wrench = load_.wrenchAt(solution_.displacement.rotation, solution_.displacement.translation);
    tracker_.update(tipsNow_, wrench, solution_);
    out.tipsM = mode_ == TeleopMode::Drive ? drivenTips_ : t.tipsM;
    if (!solution_.feasible)
        return Verdict{Withheld::Infeasible, static_cast<int>(solution_.failure), solution_.failingFinger,
                       solution_.failingForceNewton, 0.0};
    out.forcesN = toFloats(solution_.finalForce);
    const int over = firstFingerOverLimit(out.forcesN, maxForceN_);
    if (over >= 0)
        return Verdict{Withheld::OverLimit, 0, over + 1, forceMagnitudeN(out.forcesN, over), maxForceN_[over]};
    return {};
}

QString TeleopLoop::explain(const Verdict& v) const {
    if (v.reason != Withheld::Infeasible) return CommandSource::explain(v);
    switch (static_cast<grasp::StepFailure>(v.code)) {
    case grasp::StepFailure::Slip:
        //: Slip: the fingertips no longer move as one rigid body with the object.
        return QCoreApplication::translate("trigrasp::hw::TeleopLoop",
                                           "the fingertips slip: they no longer move rigidly with the object");
    case grasp::StepFailure::NoFiniteK:
        //: k is the squeeze (internal force scale); the friction cone bounds a fingertip force.
        return QCoreApplication::translate("trigrasp::hw::TeleopLoop",
                                           "no squeeze k keeps the force of finger %1 inside its friction cone")
            .arg(v.finger);
    case grasp::StepFailure::OverForceLimit:
        return QCoreApplication::translate("trigrasp::hw::TeleopLoop",
                                           "finger %1 would need %2 N, above its force limit")
            .arg(v.finger)
            .arg(v.valueN, 0, 'f', 3);
    case grasp::StepFailure::Degenerate:
        return QCoreApplication::translate("trigrasp::hw::TeleopLoop",
                                           "the fingertips lie on one line: no force can hold the object");
    case grasp::StepFailure::OutOfRange:
        return QCoreApplication::translate("trigrasp::hw::TeleopLoop",
                                           "the forces or distances are too large or too small to compute with");
    case grasp::StepFailure::None: break;
    }
    return QCoreApplication::translate("trigrasp::hw::TeleopLoop", "the initial grasp is not feasible");
}

}  // namespace trigrasp::hw
