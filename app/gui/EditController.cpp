#include "EditController.h"

#include "UndoCommands.h"
#include "document/GraspDocument.h"

#include <QUndoStack>

namespace trigrasp::app {

EditController::EditController(widgets::GraspDocument* doc, QUndoStack* stack, QObject* parent)
    : QObject(parent), doc_(doc), stack_(stack) {}

void EditController::record(const QString& text, const std::function<void()>& edit) {
    DocumentSnapshot before = capture(*doc_);
    edit();
    stack_->push(new SnapshotCommand(doc_, std::move(before), capture(*doc_), text));
    ++drag_;  // a later drag never merges across another edit
}

void EditController::applyScene(const scene::Scene& scene, const QString& text) {
    record(text, [&] { doc_->setScene(scene); });
}

void EditController::placeContact(int finger, const grasp::Contact& c) {
    record(tr("Place contact %1").arg(finger + 1), [&] { doc_->setContact(finger, c); });
}

void EditController::clearContacts() {
    record(tr("Clear contacts"), [&] { doc_->clearContacts(); });
}

void EditController::resetPose() {
    const Eigen::Isometry3d before = doc_->worldFromObject();
    doc_->resetPose();
    recordPose(before, tr("Reset object pose"), -1);
}

void EditController::translate(const Eigen::Vector3d& d) {
    const Eigen::Isometry3d before = doc_->worldFromObject();
    doc_->translate(d);
    recordPose(before, tr("Move object"), drag_);
}

void EditController::rotate(const Eigen::Vector3d& axis, double angle) {
    const Eigen::Isometry3d before = doc_->worldFromObject();
    doc_->rotateAboutCentre(axis, angle);
    recordPose(before, tr("Rotate object"), drag_);
}

void EditController::dragFinished() { ++drag_; }

void EditController::recordPose(const Eigen::Isometry3d& before, const QString& text, int drag) {
    stack_->push(new PoseCommand(doc_, before, doc_->worldFromObject(), drag, text));
}

}  // namespace trigrasp::app
