// Where the view's edits go: the window records each on its undo stack
// (app/gui/EditController); a test may send them straight to a document
// (DirectEdits). ViewportBinding turns drags and clicks into these calls.
#pragma once

#include <Eigen/Geometry>

#include "grasp/GraspTypes.h"

namespace trigrasp::widgets {

class GraspDocument;

class EditSink {
public:
    virtual ~EditSink() = default;
    virtual void translate(const Eigen::Vector3d& deltaWorld) = 0;
    virtual void rotate(const Eigen::Vector3d& axisWorld, double angleRad) = 0;
    /// The scene's hand by its base: moved, and turned about the base's origin.
    virtual void translateHand(const Eigen::Vector3d& deltaWorld) = 0;
    virtual void rotateHand(const Eigen::Vector3d& axisWorld, double angleRad) = 0;
    /// Contact FINGER (0..2) at a point of the object (object frame).
    virtual void placeContact(int finger, const grasp::Contact& contactObject) = 0;
    /// A drag (of the object or a contact) ended: what it did is one edit.
    virtual void dragFinished() = 0;
};

/// Edits applied to the document as they come, without undo.
class DirectEdits : public EditSink {
public:
    explicit DirectEdits(GraspDocument& document) : document_(document) {}
    void translate(const Eigen::Vector3d& deltaWorld) override;
    void rotate(const Eigen::Vector3d& axisWorld, double angleRad) override;
    void translateHand(const Eigen::Vector3d& deltaWorld) override;
    void rotateHand(const Eigen::Vector3d& axisWorld, double angleRad) override;
    void placeContact(int finger, const grasp::Contact& contactObject) override;
    void dragFinished() override {}

private:
    GraspDocument& document_;
};

}  // namespace trigrasp::widgets
