#include "HandLink.h"

#include "document/GraspDocument.h"
#include "hand/HandPanel.h"
#include "hw/teleop/TeleopLoop.h"

namespace trigrasp::app {

HandLink::HandLink(widgets::GraspDocument* document, widgets::HandPanel* panel, QObject* parent)
    : QObject(parent), document_(document), panel_(panel) {
    connect(document_, &widgets::GraspDocument::graspRebuilt, this, &HandLink::rebuildLoop);
    connect(document_, &widgets::GraspDocument::solutionChanged, this, &HandLink::sendDrivenPose);
    connect(panel_, &widgets::HandPanel::objectDisplacementFromHand, this,
            [this](const Eigen::Isometry3d& displacement) {
                if (panel_->mode() != hw::TeleopMode::FollowHand) return;
                applyingHandPose_ = true;
                document_->setPose(displacement * document_->scene().object.worldFromObject);
                applyingHandPose_ = false;
            });
    // The DYNAMIXEL backend drives the scene's hand where it stands at Connect.
    connect(panel_, &widgets::HandPanel::connecting, this, [this] {
        const widgets::HandTrack* hand = document_->hand();
        const auto& ref = document_->scene().hand;
        panel_->setServoHand(hand ? QString::fromStdString(hand->path()) : QString(),
                             ref ? std::optional(ref->worldFromHand) : std::nullopt);
    });
    rebuildLoop();
}

HandLink::~HandLink() {
    if (!panel_) return;
    disconnect(panel_, nullptr, this,
               nullptr);  // the document may be going too: no pose from the hand now
    panel_->setTeleopLoop(nullptr);
}

void HandLink::rebuildLoop() {
    // The panel closes a running session (ESTOP when commanding) before the loop goes.
    if (!panel_) return;
    const grasp::GraspTracker* tracker = document_->tracker();
    if (!tracker || !tracker->initial().feasible) {
        panel_->setTeleopLoop(nullptr);
        return;
    }
    hw::TeleopLoad load;
    load.massKg = document_->massKg();
    load.centerOfMassInitial =
        document_->scene().object.worldFromObject * document_->centreOfMassObject();
    load.gravity = document_->scene().environment.gravity;
    load.userWrench = document_->scene().externalWrench;
    panel_->setTeleopLoop(std::make_shared<hw::TeleopLoop>(tracker->spec(), load));
}

void HandLink::sendDrivenPose() {
    if (applyingHandPose_ || !panel_ || !panel_->hasTeleopLoop() ||
        panel_->mode() != hw::TeleopMode::Drive)
        return;
    panel_->setDrivenDisplacement(document_->worldFromObject() *
                                  document_->scene().object.worldFromObject.inverse());
}

}  // namespace trigrasp::app
