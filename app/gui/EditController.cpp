#include "EditController.h"

#include <QUndoStack>

#include "UndoCommands.h"
#include "document/CoreText.h"
#include "document/GraspDocument.h"

namespace trigrasp::app {

EditController::EditController(widgets::GraspDocument* doc, QUndoStack* stack, QObject* parent)
    : QObject(parent), doc_(doc), stack_(stack) {}

void EditController::record(EditLabel label, const std::function<void()>& edit) {
    DocumentSnapshot before = capture(*doc_);
    try {
        edit();
    } catch (const std::exception& e) {
        // An edit the document refuses: no exception leaves a slot (it would
        // end the program), and the document goes back to where it was.
        restore(*doc_, before);
        emit editRefused(tr("%1 was not applied: %2").arg(label(), widgets::errorText(e)));
        return;
    }
    stack_->push(new SnapshotCommand(doc_, std::move(before), capture(*doc_), std::move(label)));
    ++drag_;  // a later drag never merges across another edit
}

void EditController::retranslate() {
    // Every command on the stack is one of ours, made non-const by push().
    for (int i = 0; i < stack_->count(); ++i)
        const_cast<LabelledCommand*>(static_cast<const LabelledCommand*>(stack_->command(i)))
            ->retranslate();
}

void EditController::applyScene(const scene::Scene& scene, const std::function<QString()>& label) {
    // The parameters do not place the hand: its base stays where a drag put
    // it since the panel last read the scene.
    scene::Scene next = scene;
    next.hand = doc_->scene().hand;
    record(label, [&] { doc_->setScene(next); });
}

void EditController::setUnitScale(double unitScale, const std::function<QString()>& label) {
    record(label, [&] { doc_->setUnitScale(unitScale); });
}

void EditController::placeContact(int finger, const grasp::Contact& c) {
    record([finger] { return tr("Place contact %1").arg(finger + 1); },
           [&] { doc_->setContact(finger, c); });
}

void EditController::clearContacts() {
    record([] { return tr("Clear contacts"); }, [&] { doc_->clearContacts(); });
}

void EditController::resetPose() {
    const Eigen::Isometry3d before = doc_->worldFromObject();
    doc_->resetPose();
    recordPose(
        before, [] { return tr("Reset object pose"); }, -1);
}

void EditController::translate(const Eigen::Vector3d& d) {
    const Eigen::Isometry3d before = doc_->worldFromObject();
    doc_->translate(d);
    recordPose(
        before, [] { return tr("Move object"); }, drag_);
}

void EditController::rotate(const Eigen::Vector3d& axis, double angle) {
    const Eigen::Isometry3d before = doc_->worldFromObject();
    doc_->rotateAboutCentre(axis, angle);
    recordPose(
        before, [] { return tr("Rotate object"); }, drag_);
}

void EditController::translateHand(const Eigen::Vector3d& d) {
    const Eigen::Isometry3d before = doc_->worldFromHand();
    doc_->translateHand(d);
    stack_->push(new PoseCommand(
        doc_, before, doc_->worldFromHand(), drag_, [] { return tr("Move hand"); },
        PoseCommand::Body::Hand));
}

void EditController::rotateHand(const Eigen::Vector3d& axis, double angle) {
    const Eigen::Isometry3d before = doc_->worldFromHand();
    doc_->rotateHand(axis, angle);
    stack_->push(new PoseCommand(
        doc_, before, doc_->worldFromHand(), drag_, [] { return tr("Turn hand"); },
        PoseCommand::Body::Hand));
}

void EditController::dragFinished() { ++drag_; }

void EditController::recordPose(const Eigen::Isometry3d& before, EditLabel label, int drag) {
    stack_->push(new PoseCommand(doc_, before, doc_->worldFromObject(), drag, std::move(label)));
}

}  // namespace trigrasp::app
