// Every edit of the open grasp goes through here onto one QUndoStack:
// parameter and scene settings, contacts, and the pose (a drag is one
// command, closed by dragFinished()). The view's edits come through
// widgets::ViewportBinding, for which this is the EditSink.
#pragma once

#include <Eigen/Geometry>
#include <QObject>
#include <functional>

#include "UndoCommands.h"
#include "document/EditSink.h"
#include "grasp/GraspTypes.h"
#include "scene/Scene.h"

class QUndoStack;

namespace trigrasp::widgets {
class GraspDocument;
}

namespace trigrasp::app {

class EditController : public QObject, public widgets::EditSink {
    Q_OBJECT
public:
    EditController(widgets::GraspDocument* doc, QUndoStack* stack, QObject* parent = nullptr);

    QUndoStack* stack() const { return stack_; }
    /// Runs EDIT on the document and records it as one undoable command,
    /// named by LABEL in the language of the moment. An edit that throws is
    /// undone and reported by editRefused, not recorded.
    void record(EditLabel label, const std::function<void()>& edit);
    /// Names every command of the history again in the current language.
    void retranslate();

signals:
    /// An edit was refused and undone; REASON says which and why.
    void editRefused(const QString& reason);

public slots:
    void applyScene(const trigrasp::scene::Scene& scene, const std::function<QString()>& label);
    /// The object's unit (GraspDocument::setUnitScale); a refusal is said by editRefused.
    void setUnitScale(double unitScale, const std::function<QString()>& label);
    void placeContact(int finger, const trigrasp::grasp::Contact& contactObject) override;
    void clearContacts();
    void resetPose();
    void translate(const Eigen::Vector3d& deltaWorld) override;
    void rotate(const Eigen::Vector3d& axisWorld, double angleRad) override;
    void translateHand(const Eigen::Vector3d& deltaWorld) override;
    void rotateHand(const Eigen::Vector3d& axisWorld, double angleRad) override;
    void dragFinished() override;

private:
    void recordPose(const Eigen::Isometry3d& before, EditLabel label, int drag);

    widgets::GraspDocument* doc_;
    QUndoStack* stack_;
    int drag_ = 0;
};

}  // namespace trigrasp::app
