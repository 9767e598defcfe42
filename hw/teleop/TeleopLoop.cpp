#include "hw/teleop/TeleopLoop.h"

#include <pthread.h>
#include <sched.h>

#include <QCoreApplication>
#include <atomic>
#include <cmath>
#include <limits>
#include <optional>
#include <utility>

#include "grasp/FailureText.h"
#include "hw/codec/ForceLimit.h"
#include "widgets/document/CoreText.h"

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
    : planned_(spec),
      tracker_(planned_),
      load_(load),
      drivenTips_(toFloats(tracker_.tipsInitial())) {
    // Until the hand reports its limits, the scene's (or none: +inf).
    for (int j = 0; j < 3; ++j)
        maxForceN_[j] = spec.maxForceNewton ? static_cast<float>((*spec.maxForceNewton)[j])
                                            : std::numeric_limits<float>::infinity();
}

void TeleopLoop::setDrivenDisplacement(const Eigen::Isometry3d& driven) {
    driven_ = driven;
    updateDrivenTips();
}

void TeleopLoop::updateDrivenTips() {
    grasp::Triple moved;
    for (int j = 0; j < 3; ++j) moved[j] = driven_ * tracker_.tipsInitial()[j];
    drivenTips_ = toFloats(moved);
}

Floats9 TeleopLoop::approachTargets() const { return toFloats(planned_.tipsInitial()); }

void TeleopLoop::onConnected(const std::array<float, 3>& handMaxForceN) {
    for (int j = 0; j < 3; ++j) maxForceN_[j] = std::min(maxForceN_[j], handMaxForceN[j]);
}

void TeleopLoop::onApproach() {
    settle_.reset();  // a grasp still being taken for the last approach is dropped
    if (taken_) tracker_ = planned_;
    taken_ = false;
    usable_ = true;
    unusableReason_ = Text();
    solution_ = grasp::ForceSolution{};
    updateDrivenTips();
}

/// A grasp taken at measured fingertips: built on the settle thread, adopted on the caller's.
struct TeleopLoop::SettleJob {
    grasp::GraspSpec spec;
    int worstFinger = 1;
    double worstM = -1.0;
    std::optional<grasp::GraspTracker> tracker;
    Text error;  ///< why no tracker (invalid there)
    std::atomic<bool> done{false};
};

TeleopLoop::~TeleopLoop() {
    if (settleThread_.joinable()) settleThread_.join();
}

QString TeleopLoop::onSettled(const Telemetry& t) {
    beginSettle(t);
    settleThread_.join();
    return finishSettle();
}

void TeleopLoop::beginSettle(const Telemetry& t) {
    // The plan's normals (validated, unit), friction, limits; the measured
    // positions; the initial grasping force solved for them (a given one
    // belonged to the planned positions).
    auto job = std::make_shared<SettleJob>();
    job->spec = planned_.spec();
    const grasp::Triple measured = toTriple(t.tipsM);
    for (int j = 0; j < 3; ++j) {
        job->spec.contacts[j].position = measured[j];
        const double off = (measured[j] - planned_.tipsInitial()[j]).norm();
        if (off > job->worstM) {
            job->worstM = off;
            job->worstFinger = j + 1;
        }
    }
    job->spec.initialGraspForce.reset();
    if (settleThread_.joinable())
        settleThread_.detach();  // an earlier one, dropped: it ends on its own
    settle_ = job;
    settleThread_ = std::thread([job] {
        // Not at the link thread's real-time priority (a thread inherits it):
        // the solve must not starve the hand's simulator, the GUI or the
        // kernel's serial work on the other core.
        const sched_param normal{};
        ::pthread_setschedparam(::pthread_self(), SCHED_OTHER, &normal);
        try {
            job->tracker.emplace(job->spec);
        } catch (const grasp::InputError& e) {
            job->error = e.text();
        } catch (const std::exception& e) {
            job->error = Text(std::string(e.what()));
        }
        job->done.store(true, std::memory_order_release);
    });
}

bool TeleopLoop::settleReady() { return !settle_ || settle_->done.load(std::memory_order_acquire); }

QString TeleopLoop::finishSettle() {
    if (!settle_) return {};
    const std::shared_ptr<SettleJob> job = std::move(settle_);
    if (settleThread_.joinable()) settleThread_.join();  // done: returns at once
    solution_ = grasp::ForceSolution{};  // the last step's displacement was against the old grasp
    if (job->tracker) {
        usable_ = job->tracker->initial().feasible;
        if (!usable_) unusableReason_ = job->tracker->initial().reason;
        tracker_ = std::move(*job->tracker);
        taken_ = true;
    } else {
        tracker_ = planned_;
        taken_ = false;
        usable_ = false;
        unusableReason_ = job->error;
    }
    updateDrivenTips();
    if (!usable_) return {};  // compute() withholds; explain() says why
    //: The grasp is rebuilt where the fingertips came to rest; the offset is the largest distance
    //: from the planned fingertip.
    return QCoreApplication::translate(
               "trigrasp::hw::TeleopLoop",
               "grasp taken at the measured fingertips (largest offset from the plan: "
               "finger %1, %2 mm)")
        .arg(job->worstFinger)
        .arg(job->worstM * 1000.0, 0, 'f', 1);
}

Verdict TeleopLoop::compute(const Telemetry& t, Command& out) {
    for (int j = 0; j < 3; ++j)
        tipsNow_[j] = grasp::Vec3(t.tipsM[3 * j], t.tipsM[3 * j + 1], t.tipsM[3 * j + 2]);
    // The weight's moment follows the object: use the last step's displacement.
    const grasp::Wrench wrench =
        load_.wrenchAt(solution_.displacement.rotation, solution_.displacement.translation);
    tracker_.update(tipsNow_, wrench, solution_);
    if (mode_ == TeleopMode::Drive) {
        out.tipsM = drivenTips_;
    } else {
        // Where the grasp is, not where each reading says: the grasp's tips
        // turned by the fitted rotation about their centroid, which is put
        // where the measured centroid is. The measured tips sent back fed
        // each finger's sensor noise to its servo, and the fingers random-
        // walked apart into slip (half the COMMANDs withheld at 0.2 mm of
        // noise). Only the non-rigid part of the noise is taken out: the fit's
        // own translation passes through finger 1, so it is not used.
        const grasp::Triple& tips0 = tracker_.tipsInitial();
        const grasp::Vec3 centre0 = (tips0[0] + tips0[1] + tips0[2]) / 3.0;
        const grasp::Vec3 centre = (tipsNow_[0] + tipsNow_[1] + tipsNow_[2]) / 3.0;
        for (int j = 0; j < 3; ++j)
            rigidTips_[j] = solution_.displacement.rotation * (tips0[j] - centre0) + centre;
        const bool fitted =
            rigidTips_[0].allFinite() && rigidTips_[1].allFinite() && rigidTips_[2].allFinite();
        out.tipsM = fitted ? toFloats(rigidTips_) : t.tipsM;
    }
    if (!usable_) return Verdict{Withheld::Infeasible, kNoGraspAtTips, 0, 0.0, 0.0};
    if (!solution_.feasible)
        return Verdict{Withheld::Infeasible, static_cast<int>(solution_.failure),
                       solution_.failingFinger,
                       solution_.failure == grasp::StepFailure::Slip ? solution_.rigidityResidual
                                                                     : solution_.failingForceNewton,
                       0.0};
    out.forcesN = toFloats(solution_.finalForce);
    const int over = firstFingerOverLimit(out.forcesN, maxForceN_);
    if (over >= 0)
        return Verdict{Withheld::OverLimit, 0, over + 1, forceMagnitudeN(out.forcesN, over),
                       maxForceN_[over]};
    return {};
}

QString TeleopLoop::explain(const Verdict& v) const {
    if (v.reason != Withheld::Infeasible) return CommandSource::explain(v);
    if (v.code == kNoGraspAtTips)
        //: The grasp rebuilt where the fingertips came to rest is invalid or has no feasible
        //: grasping force; %1 says why.
        return QCoreApplication::translate(
                   "trigrasp::hw::TeleopLoop",
                   "the initial grasp is not feasible at the measured fingertips: %1")
            .arg(widgets::toQt(unusableReason_));
    // The step's failure as the window and the command line say it.
    grasp::ForceSolution s;
    s.failure = static_cast<grasp::StepFailure>(v.code);
    s.failingFinger = v.finger;
    if (s.failure == grasp::StepFailure::Slip)
        s.rigidityResidual = v.valueN;
    else
        s.failingForceNewton = v.valueN;
    return widgets::toQt(grasp::explainFailure(s, tracker_.spec()));
}

}  // namespace trigrasp::hw
