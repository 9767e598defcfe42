// The teleoperation loop: measured fingertips from TELEMETRY go through the
// same GraspTracker as the viewport; its final forces become the next
// COMMAND. Nothing is scaled: an infeasible or over-limit solution is
// withheld with its reason. compute() allocates nothing.
#pragma once

#include "grasp/GraspTracker.h"
#include "hw/link/CommandSource.h"
#include "hw/teleop/TeleopLoad.h"

#include <Eigen/Geometry>
#include <array>

namespace trigrasp::hw {

enum class TeleopMode {
    FollowHand,  ///< the object pose comes from the hand's fingertips; targets are where they are
    Drive,       ///< targets are the initial fingertips moved by the driven object pose
};

class TeleopLoop : public CommandSource {
public:
    /// spec in the hand (task) frame; throws grasp::InputError on a bad spec.
    TeleopLoop(const grasp::GraspSpec& spec, const TeleopLoad& load);

    void setMode(TeleopMode m) { mode_ = m; }
    TeleopMode mode() const { return mode_; }
    /// Drive mode: objectNow = driven * objectInitial (hand frame).
    void setDrivenDisplacement(const Eigen::Isometry3d& driven);

    const grasp::GraspTracker& tracker() const { return tracker_; }
    /// The solution of the last compute(), feasible or not.
    const grasp::ForceSolution& solution() const { return solution_; }
    /// The limits in force: the hand's, once connected.
    const std::array<float, 3>& maxForceN() const { return maxForceN_; }

    Floats9 approachTargets() const override;
    void onConnected(const std::array<float, 3>& handMaxForceN) override;
    Verdict compute(const Telemetry& t, Command& out) override;
    QString explain(const Verdict& v) const override;

private:
    grasp::GraspTracker tracker_;
    TeleopLoad load_;
    TeleopMode mode_ = TeleopMode::FollowHand;
    Floats9 drivenTips_{};
    grasp::ForceSolution solution_;
    grasp::Triple tipsNow_{};
    std::array<float, 3> maxForceN_{};
};

/// Three fingertips as 9 floats and back.
Floats9 toFloats(const grasp::Triple& t);
grasp::Triple toTriple(const Floats9& f);

}  // namespace trigrasp::hw
