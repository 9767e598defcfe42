// The open grasp: scene, mesh, tracker, the object's current pose and the
// latest solution, plus the ViewState the viewport draws. Every client (the
// viewport, panels, the headless paths, the frame benchmark) goes through it,
// so what is shown is always a field of one ForceSolution.
#pragma once

#include <QObject>
#include <QSize>
#include <QString>
#include <QStringList>
#include <memory>
#include <optional>

#include "document/HandTrack.h"
#include "document/OverlayText.h"
#include "grasp/GraspTracker.h"
#include "scene/AutoPlacement.h"
#include "scene/CollisionWorld.h"
#include "scene/MassProperties.h"
#include "scene/Mesh.h"
#include "scene/MeshLoader.h"
#include "scene/RayPicker.h"
#include "scene/Scene.h"
#include "viewport/ViewState.h"

namespace trigrasp::widgets {

class GraspDocument : public QObject {
    Q_OBJECT
public:
    /// Changes made while a Batch lives are solved once, when it ends, with
    /// one solutionChanged: an undo that sets the contacts, the scene and the
    /// pose gave the plots a point for each, the first at a pose that never was.
    class Batch {
    public:
        explicit Batch(GraspDocument& doc);
        ~Batch();
        Batch(const Batch&) = delete;
        Batch& operator=(const Batch&) = delete;

    private:
        GraspDocument& doc_;
    };

    explicit GraspDocument(QObject* parent = nullptr);
    ~GraspDocument() override;

    /// Loads a scene file and its mesh synchronously. False with a reason;
    /// the mesh loader's warnings go to *WARNINGS.
    bool loadScene(const QString& path, QString* error, QStringList* warnings = nullptr);
    /// Opens a bare mesh: a new scene with the object resting on the table
    /// (units guessed from its size) and three contacts placed automatically.
    /// The loader's warnings, and a failed placement (then no contacts), go
    /// to *WARNINGS.
    bool loadMesh(const QString& path, QString* error, QStringList* warnings = nullptr);
    /// A loaded bare mesh as a new document (both loadMesh and the window's
    /// File > Open): resting on the table, three contacts placed
    /// automatically. Returns why no contacts could be placed, else empty.
    QString openMesh(const QString& path, scene::MeshPtr mesh, double unitScale);
    /// Contacts off the mesh's surface or with normals out of it, one line
    /// each naming the contact (scene::checkContacts); empty when all is well.
    QStringList contactWarnings() const;
    /// What opening LOAD's mesh into this document found wrong, once it is
    /// set: the loader's repairs, the mass properties' warnings
    /// (scene::meshWarnings) and contactWarnings(). Every way of opening a
    /// file says these.
    QStringList openWarnings(const scene::MeshLoadResult& load) const;
    /// Takes a scene whose mesh is already loaded (worker-thread loads end here).
    /// Throws std::exception for a scene the collision world refuses (a
    /// capsule shorter than its two caps); the document is then unchanged.
    void setScene(const scene::Scene& scene, scene::MeshPtr mesh, const QString& path);

    const scene::Scene& scene() const { return scene_; }
    const scene::MeshPtr& mesh() const { return mesh_; }
    const QString& path() const { return path_; }
    const ViewState& viewState() const { return view_; }

    /// The tracker for the current contacts and friction, or null when the
    /// contacts are incomplete or invalid (graspError() says why).
    const grasp::GraspTracker* tracker() const { return tracker_.get(); }
    QString graspError() const;
    /// Why the grasp as computed is not feasible, in the user's language:
    /// graspError() without a solution, the step's failure
    /// (grasp::explainFailure) with one; empty when it is feasible. The
    /// Results panel, the status bar and the view's banner all say this.
    QString failureText() const;
    /// Decimals for the solution's forces in newtons: three, more for a light
    /// object, so that its largest force keeps three significant digits (a
    /// 0.1 g object's forces, about 3e-4 N, read 0.000 with three).
    static int forceDecimals(const grasp::ForceSolution& s);
    const grasp::ForceSolution& solution() const { return solution_; }
    bool hasSolution() const { return tracker_ != nullptr && tracker_->initial().feasible; }

    Eigen::Isometry3d worldFromObject() const { return worldFromObject_; }
    grasp::Triple tipsNow() const;
    grasp::Wrench requiredWrench()
        const;  ///< weight plus the external wrench, about the world origin
    Eigen::Vector3d centreOfMassObject() const;
    double massKg() const;

    int placedContacts() const { return placed_; }
    const scene::MassProperties& massProperties() const { return massProperties_; }
    /// Colliding pairs at the current pose (from the last recompute).
    const std::vector<scene::CollisionPair>& collisions() const { return *collisions_; }
    /// The grasp as shown: tracker feasible at this pose and nothing collides.
    bool graspOk() const { return hasSolution() && solution_.feasible && collisions_->empty(); }

    /// The scene's hand as it stands in this frame, or null when the scene
    /// has none or it could not be loaded (handProblem() says why).
    const HandTrack* hand() const { return hand_.get(); }
    QString handProblem() const { return handProblem_; }
    /// The hand's base in the world (the scene's hand.pose); identity without a hand.
    Eigen::Isometry3d worldFromHand() const;

public slots:
    void setPose(const Eigen::Isometry3d& worldFromObject);
    void translate(const Eigen::Vector3d& deltaWorld);
    void rotateAboutCentre(const Eigen::Vector3d& axisWorld, double angleRad);
    void resetPose();
    /// Places the scene's hand's base (the scene's hand.pose); nothing without a hand.
    void setHandPose(const Eigen::Isometry3d& worldFromHand);
    void translateHand(const Eigen::Vector3d& deltaWorld);
    /// Turns the hand about its base's origin.
    void rotateHand(const Eigen::Vector3d& axisWorld, double angleRad);
    /// Replaces contact i (object frame); rebuilds the tracker.
    void setContact(int finger, const grasp::Contact& contactObject);
    void clearContacts();
    /// Three contacts 120 degrees apart (scene::searchPlacement): the first
    /// placement, from the horizontal plane through the centre of mass on,
    /// whose grasp is feasible at the current pose and whose fingers collide
    /// with nothing. False, with why none works, when none does.
    bool autoPlaceContacts(QString* error = nullptr);
    /// Picks the object surface along a world ray and puts contact `finger`
    /// there (object frame, inward normal). False when the ray misses.
    bool placeContact(int finger, const Eigen::Vector3d& originWorld,
                      const Eigen::Vector3d& directionWorld);
    /// The surface point (object frame, inward smoothed normal) along a world
    /// ray at the current pose, without changing anything.
    std::optional<grasp::Contact> pickSurface(const Eigen::Vector3d& originWorld,
                                              const Eigen::Vector3d& directionWorld) const;
    void setFriction(const grasp::Friction& friction);
    /// Parameter edits: same mesh, new settings. Throws as the other setScene,
    /// leaving the document unchanged.
    void setScene(const scene::Scene& scene);
    /// As setScene(SCENE), with MESH in place of the current one: the same
    /// object at another scale (a unit change undone or redone). The scene
    /// replaced is not a new one: the history and the undo stack stay.
    void setSceneAndMesh(const scene::Scene& scene, scene::MeshPtr mesh);
    /// The object's file in another unit: UNITSCALE file units to metres
    /// (object.unit_scale). The mesh is scaled about the object frame's origin
    /// by the ratio of the scales, as loading the file at the new scale would;
    /// the contacts and a centre-of-mass override are points of the object
    /// and scale with it (normals unchanged); a mass given in kg stays, one
    /// from the density follows the volume. Both poses keep their rotation and
    /// move so that the point under the centre of the object's bounding box,
    /// at its lowest height (at the scene's pose), stays where it is: an
    /// object resting on the table still rests on it. Throws std::exception,
    /// leaving the document unchanged, for a scale that is not finite and
    /// positive and when a grasp that could be built would no longer be
    /// (its contacts outside the size range the grasp is computed in).
    void setUnitScale(double unitScale);
    void setViewOptions(const ViewOptions& options);
    /// The quality map and the previewed grasp the view draws (widgets/qualityview).
    void setQualityMap(const QualityMapItem& map);
    void setGraspPreview(const GraspPreviewItem& preview);
    void setViewSize(QSize size);
    /// Redraws the view's legend and banner in the current language and
    /// locale (after a language switch).
    void retranslate();
    /// Text size of the view's legend and banner relative to the view's own
    /// (1; projector mode sets 2).
    void setOverlayScale(double scale);

signals:
    void sceneReplaced();
    void contactsCleared();
    void graspRebuilt();
    void solutionChanged();
    void viewChanged();
    /// The mesh was replaced by the same object at another size (a unit
    /// change, its undo), after the view state shows the new size.
    void objectResized();
    /// Another hand was loaded, or none (after sceneReplaced or a scene edit).
    void handReplaced();

private:
    void rebuildTracker();
    void rebuildSceneServices(const scene::Scene& s, const scene::MeshPtr& mesh);
    void recompute();
    void refreshView();
    void refreshOverlay();
    // GraspDocumentHand.cpp: the scene's hand in the document.
    void loadHand(const scene::Scene& s, const QString& scenePath);
    void updateHand(const scene::Scene& next);
    void followHand();

public:
    /// The view's banner: failureText() or the first collision, as a
    /// sentence (capitalised); empty when the grasp is feasible and clear.
    QString bannerText() const;
    /// Translated names for the view's feedback ("finger 3 collides with the table").
    static QString bodyName(const scene::BodyId& body);
    static QString collisionText(const scene::CollisionPair& pair);
    /// As collisionText, with a hand link named by its URDF name.
    QString describeCollision(const scene::CollisionPair& pair) const;
    /// PAIR with a finger as body a when one of the two is a finger.
    static scene::CollisionPair fingerFirst(scene::CollisionPair pair);
    /// Why automatic placement found nothing, translated.
    static QString placementFailure(const scene::PlacementOutcome& outcome);

private:
    scene::Scene scene_;
    scene::MeshPtr mesh_;
    QString path_;
    std::unique_ptr<grasp::GraspTracker> tracker_;
    scene::MassProperties massProperties_;
    std::unique_ptr<scene::RayPicker> picker_;
    std::unique_ptr<scene::CollisionWorld> collisionWorld_;
    const std::vector<scene::CollisionPair>* collisions_ = &noCollisions_;
    std::vector<scene::CollisionPair> noCollisions_;
    scene::BulletMeshPtr bullet_;  ///< the object's Bullet mesh, shared with the hand's collisions
    std::unique_ptr<HandTrack> hand_;
    QString handProblem_;
    std::vector<scene::CollisionPair> withHand_;  ///< the object's pairs and the hand's links'
    Text graspProblem_;  ///< why there is no feasible initial grasp with three contacts
    grasp::ForceSolution solution_;
    Eigen::Isometry3d worldFromObject_ = Eigen::Isometry3d::Identity();
    int placed_ = 3;
    ViewState view_;
    QSize viewSize_{1280, 720};
    double overlayScale_ = 1.0;
    int batch_ = 0;                  ///< open Batch scopes
    bool recomputePending_ = false;  ///< a change inside them waits for the end
    bool resizePending_ = false;     ///< objectResized waits for the recompute that shows it
    OverlayText overlay_;            ///< what the legend and banner images show
    bool overlayValid_ = false;      ///< false: paint them again
};

}  // namespace trigrasp::widgets
