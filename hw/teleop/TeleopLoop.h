// The teleoperation loop: measured fingertips from TELEMETRY go through the
// same GraspTracker as the viewport; its final forces become the next
// COMMAND. Nothing is scaled: an infeasible or over-limit solution is
// withheld with its reason. compute() allocates nothing.
//
// Every approach aims at the planned fingertips. A real finger is often
// stopped by the object a little short of its target (within the approach
// tolerance, 2 mm, but beyond the tracker's slip tolerance, 1 % of the grasp
// size): measured against the plan every step would be slip. So once the
// fingertips have settled, onSettled() takes the grasp where they are: the
// tracker is rebuilt from the planned spec with the measured contact
// positions (planned normals, friction and force limits; the initial
// grasping force solved again). That rebuild allocates and solves; it runs
// once per approach, never per frame.
#pragma once

#include <Eigen/Geometry>
#include <array>
#include <memory>
#include <string>
#include <thread>

#include "grasp/GraspTracker.h"
#include "hw/link/CommandSource.h"
#include "hw/teleop/TeleopLoad.h"

namespace trigrasp::hw {

enum class TeleopMode {
    FollowHand,  ///< the object pose comes from the hand's fingertips; targets are the grasp at
                 ///< that pose
    Drive,       ///< targets are the initial fingertips moved by the driven object pose
};

class TeleopLoop : public CommandSource {
public:
    /// spec in the hand (task) frame; throws grasp::InputError on a bad spec.
    TeleopLoop(const grasp::GraspSpec& spec, const TeleopLoad& load);
    ~TeleopLoop() override;
    TeleopLoop(const TeleopLoop&) = delete;
    TeleopLoop& operator=(const TeleopLoop&) = delete;

    /// Withheld::Infeasible code of a grasp that could not be taken at the
    /// measured fingertips (invalid there, or no feasible initial grasp).
    static constexpr int kNoGraspAtTips = -1;

    void setMode(TeleopMode m) { mode_ = m; }
    TeleopMode mode() const { return mode_; }
    /// Drive mode: objectNow = driven * objectInitial (hand frame). The targets
    /// are this motion applied to the current grasp's initial fingertips (the
    /// measured ones once taken); it is kept, so a new grasp moves them too.
    void setDrivenDisplacement(const Eigen::Isometry3d& driven);

    /// The grasp in use: the plan, or the one taken at the settled fingertips.
    const grasp::GraspTracker& tracker() const { return tracker_; }
    /// The planned grasp, as given (what every approach aims at).
    const grasp::GraspTracker& planned() const { return planned_; }
    /// Whether the grasp in use was taken at measured fingertips.
    bool takenAtMeasuredTips() const { return taken_; }
    /// The solution of the last compute(), feasible or not.
    const grasp::ForceSolution& solution() const { return solution_; }
    /// The limits in force: the hand's, once connected.
    const std::array<float, 3>& maxForceN() const { return maxForceN_; }

    /// The planned fingertips, whatever grasp is in use.
    Floats9 approachTargets() const override;
    void onConnected(const std::array<float, 3>& handMaxForceN) override;
    /// Back to the planned grasp. Copies a tracker: once per approach.
    void onApproach() override;
    /// Takes the grasp at t's fingertips (see the top of this file). Allocates
    /// and runs the initial-grasp solve: once per approach. When the grasp is
    /// invalid there (grasp::InputError) or its initial grasp infeasible,
    /// every compute() until the next approach withholds with kNoGraspAtTips,
    /// and explain() gives the reason.
    QString onSettled(const Telemetry& t) override;
    /// onSettled() without holding up the caller: the grasp at t's fingertips
    /// is built and solved on a thread of its own; settleReady() says when
    /// it is done, finishSettle() adopts it (what onSettled() returns).
    void beginSettle(const Telemetry& t) override;
    bool settleReady() override;
    QString finishSettle() override;
    /// An infeasible step is withheld with its grasp::StepFailure as the code
    /// and the failing finger; valueN is the force it would need, or for a
    /// slip the rigidity residual in metres.
    Verdict compute(const Telemetry& t, Command& out) override;
    /// An infeasible step as grasp::explainFailure says it, in the user's
    /// language (widgets/document/CoreText.h).
    QString explain(const Verdict& v) const override;

private:
    struct SettleJob;
    void updateDrivenTips();

    grasp::GraspTracker planned_;
    grasp::GraspTracker tracker_;
    TeleopLoad load_;
    TeleopMode mode_ = TeleopMode::FollowHand;
    bool taken_ = false;   ///< tracker_ was built at measured fingertips
    bool usable_ = true;   ///< false: no forces from the grasp at the measured fingertips (invalid
                           ///< or infeasible)
    Text unusableReason_;  ///< why not (the grasp model's message)
    Eigen::Isometry3d driven_ = Eigen::Isometry3d::Identity();
    Floats9 drivenTips_{};
    grasp::ForceSolution solution_;
    grasp::Triple tipsNow_{};
    grasp::Triple rigidTips_{};  ///< follow mode's targets: the grasp moved by the fitted motion
    std::array<float, 3> maxForceN_{};
    std::shared_ptr<SettleJob>
        settle_;  ///< the grasp being taken at the settled fingertips, if any
    std::thread settleThread_;
};

/// Three fingertips as 9 floats and back.
Floats9 toFloats(const grasp::Triple& t);
grasp::Triple toTriple(const Floats9& f);

}  // namespace trigrasp::hw
