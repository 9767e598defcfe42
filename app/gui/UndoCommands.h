// Undo for every edit of the open grasp. A command stores the full document
// state before and after (scene, current pose, placed contacts, the mesh at
// its unit), so undo puts back exactly what was there; a pose drag is one
// command, merged while the drag lasts.
#pragma once

#include <Eigen/Geometry>
#include <QUndoCommand>
#include <functional>

#include "scene/Mesh.h"
#include "scene/Scene.h"

namespace trigrasp::widgets {
class GraspDocument;
}

namespace trigrasp::app {

struct DocumentSnapshot {
    scene::Scene scene;
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    int placed = 3;
    scene::MeshPtr mesh;  ///< shared, not copied: a unit change swaps in a rescaled one
};

DocumentSnapshot capture(const widgets::GraspDocument& doc);
/// Brings the document to the snapshot through its public slots.
void restore(widgets::GraspDocument& doc, const DocumentSnapshot& snapshot);

/// A command's name in the current language ("Change μ0"): the undo
/// history is named again on every language switch.
using EditLabel = std::function<QString()>;

/// A command whose text is its label in the current language.
class LabelledCommand : public QUndoCommand {
public:
    explicit LabelledCommand(EditLabel label) : QUndoCommand(label()), label_(std::move(label)) {}
    void retranslate() { setText(label_()); }

private:
    EditLabel label_;
};

/// Any edit: before and after snapshots. The edit is already applied when pushed.
class SnapshotCommand : public LabelledCommand {
public:
    SnapshotCommand(widgets::GraspDocument* doc, DocumentSnapshot before, DocumentSnapshot after,
                    EditLabel label);
    void undo() override;
    void redo() override;

private:
    widgets::GraspDocument* doc_;
    DocumentSnapshot before_, after_;
    bool applied_ = true;
};

/// A pose change of the object or of the scene's hand (its base);
/// consecutive commands of the same drag and body merge into one.
class PoseCommand : public LabelledCommand {
public:
    enum class Body { Object = 1, Hand = 2 };
    PoseCommand(widgets::GraspDocument* doc, const Eigen::Isometry3d& before,
                const Eigen::Isometry3d& after, int drag, EditLabel label,
                Body body = Body::Object);
    void undo() override;
    void redo() override;
    int id() const override { return int(body_); }
    bool mergeWith(const QUndoCommand* other) override;

private:
    widgets::GraspDocument* doc_;
    Eigen::Isometry3d before_, after_;
    int drag_;
    Body body_;
    bool applied_ = true;
    void apply(const Eigen::Isometry3d& pose);
};

}  // namespace trigrasp::app
