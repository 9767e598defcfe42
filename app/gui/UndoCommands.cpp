#include "UndoCommands.h"

#include "document/GraspDocument.h"

namespace trigrasp::app {

DocumentSnapshot capture(const widgets::GraspDocument& doc) {
    return {doc.scene(), doc.worldFromObject(), doc.placedContacts(), doc.mesh()};
}

void restore(widgets::GraspDocument& doc, const DocumentSnapshot& s) {
    const widgets::GraspDocument::Batch once(
        doc);  // one solve and one plot point for the whole restore
    if (doc.placedContacts() > s.placed) doc.clearContacts();
    for (int i = doc.placedContacts(); i < s.placed; ++i) doc.setContact(i, s.scene.contacts[i]);
    doc.setSceneAndMesh(s.scene,
                        s.mesh);  // settings, contacts, the initial pose and the unit's mesh
    doc.setPose(s.pose);
}

SnapshotCommand::SnapshotCommand(widgets::GraspDocument* doc, DocumentSnapshot before,
                                 DocumentSnapshot after, EditLabel label)
    : LabelledCommand(std::move(label)),
      doc_(doc),
      before_(std::move(before)),
      after_(std::move(after)) {}

void SnapshotCommand::undo() { restore(*doc_, before_); }

void SnapshotCommand::redo() {
    if (applied_) {
        applied_ = false;  // pushed after the edit was made
        return;
    }
    restore(*doc_, after_);
}

PoseCommand::PoseCommand(widgets::GraspDocument* doc, const Eigen::Isometry3d& before,
                         const Eigen::Isometry3d& after, int drag, EditLabel label, Body body)
    : LabelledCommand(std::move(label)),
      doc_(doc),
      before_(before),
      after_(after),
      drag_(drag),
      body_(body) {}

void PoseCommand::apply(const Eigen::Isometry3d& pose) {
    if (body_ == Body::Hand)
        doc_->setHandPose(pose);
    else
        doc_->setPose(pose);
}

void PoseCommand::undo() { apply(before_); }

void PoseCommand::redo() {
    if (applied_) {
        applied_ = false;
        return;
    }
    apply(after_);
}

bool PoseCommand::mergeWith(const QUndoCommand* other) {
    const auto* o = static_cast<const PoseCommand*>(other);
    if (o->drag_ != drag_ || drag_ < 0) return false;
    after_ = o->after_;
    return true;
}

}  // namespace trigrasp::app
