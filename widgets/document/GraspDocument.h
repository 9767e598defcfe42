// The open grasp: scene, mesh, tracker, the object's current pose and the
// latest solution, plus the ViewState the viewport draws. Every client (the
// viewport, panels, the headless paths, the frame benchmark) goes through it,
// so what is shown is always a field of one ForceSolution.
#pragma once

#include "grasp/GraspTracker.h"
#include "scene/Mesh.h"
#include "scene/Scene.h"
#include "viewport/ViewState.h"

#include <QObject>
#include <QSize>
#include <QString>
#include <memory>
#include <optional>

namespace trigrasp::widgets {

class GraspDocument : public QObject {
    Q_OBJECT
public:
    explicit GraspDocument(QObject* parent = nullptr);
    ~GraspDocument() override;

    /// Loads a scene file and its mesh synchronously. False with a reason.
    bool loadScene(const QString& path, QString* error);
    /// Takes a scene whose mesh is already loaded (worker-thread loads end here).
    void setScene(const scene::Scene& scene, scene::MeshPtr mesh, const QString& path);

    const scene::Scene& scene() const { return scene_; }
    const scene::MeshPtr& mesh() const { return mesh_; }
    const QString& path() const { return path_; }
    const ViewState& viewState() const { return view_; }

    /// The tracker for the current contacts and friction, or null when the
    /// contacts are incomplete or invalid (graspError() says why).
    const grasp::GraspTracker* tracker() const { return tracker_.get(); }
    const QString& graspError() const { return graspError_; }
    const grasp::ForceSolution& solution() const { return solution_; }
    bool hasSolution() const { return tracker_ != nullptr && tracker_->initial().feasible; }

    Eigen::Isometry3d worldFromObject() const { return worldFromObject_; }
    grasp::Triple tipsNow() const;
    grasp::Wrench requiredWrench() const;  ///< weight plus the external wrench, about the world origin
    Eigen::Vector3d centreOfMassObject() const;
    double massKg() const;

    int placedContacts() const { return placed_; }

public slots:
    void setPose(const Eigen::Isometry3d& worldFromObject);
    void translate(const Eigen::Vector3d& deltaWorld);
    void rotateAboutCentre(const Eigen::Vector3d& axisWorld, double angleRad);
    void resetPose();
    /// Replaces contact i (object frame); rebuilds the tracker.
    void setContact(int finger, const grasp::Contact& contactObject);
    void clearContacts();
    void setFriction(const grasp::Friction& friction);
    void setScene(const scene::Scene& scene);  ///< parameter edits: same mesh, new settings
    void setViewOptions(const ViewOptions& options);
    void setViewSize(QSize size);

signals:
    void sceneReplaced();
    void graspRebuilt();
    void solutionChanged();
    void viewChanged();

private:
    void rebuildTracker();
    void recompute();
    void refreshView();
    void refreshOverlay();
    QString bannerText() const;

    scene::Scene scene_;
    scene::MeshPtr mesh_;
    QString path_;
    std::unique_ptr<grasp::GraspTracker> tracker_;
    QString graspError_;
    grasp::ForceSolution solution_;
    Eigen::Isometry3d worldFromObject_ = Eigen::Isometry3d::Identity();
    int placed_ = 3;
    ViewState view_;
    QSize viewSize_{1280, 720};
    QString overlayKey_;
};

}  // namespace trigrasp::widgets
