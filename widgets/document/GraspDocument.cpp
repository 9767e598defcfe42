#include "document/GraspDocument.h"

#include <Eigen/Geometry>
#include <QFileInfo>
#include <QLocale>
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "document/CoreText.h"
#include "document/ViewStateBuilder.h"
#include "grasp/FailureText.h"
#include "grasp/GraspModel.h"
#include "scene/AutoPlacement.h"
#include "scene/BulletMesh.h"
#include "scene/MeshLoader.h"
#include "scene/SceneChecks.h"
#include "scene/SceneGrasp.h"
#include "scene/SceneIO.h"
#include "scene/UnitChange.h"
#include "viewport/OverlayPainter.h"

namespace trigrasp::widgets {
GraspDocument::GraspDocument(QObject* parent) : QObject(parent) {}
GraspDocument::~GraspDocument() = default;

bool GraspDocument::loadScene(const QString& path, QString* error, QStringList* warnings) {
    try {
        const scene::Scene s = scene::loadScene(path.toStdString());
        const auto loaded =
            scene::loadSceneMesh(s, path.toStdString());  // its errors name object.mesh
        setScene(s, loaded.mesh, path);
        if (warnings) *warnings = openWarnings(loaded);
        return true;
    } catch (const std::exception& e) {
        if (error) *error = errorText(e);
        return false;
    }
}

bool GraspDocument::loadMesh(const QString& path, QString* error, QStringList* warnings) {
    try {
        const auto loaded = scene::loadMesh(path.toStdString(), scene::Units::Auto);
        const QString placement = openMesh(path, loaded.mesh, loaded.scale);
        if (warnings) {
            *warnings = openWarnings(loaded);
            if (!placement.isEmpty()) *warnings << placement;
        }
        return true;
    } catch (const std::exception& e) {
        if (error) *error = errorText(e);
        return false;
    }
}

QStringList GraspDocument::openWarnings(const scene::MeshLoadResult& load) const {
    QStringList out = toQt(scene::meshWarnings(load, massProperties_)) + contactWarnings();
    if (!handProblem_.isEmpty()) out << handProblem_;
    return out;
}

QStringList GraspDocument::contactWarnings() const {
    if (!picker_ || placed_ < 3) return {};
    return toQt(scene::checkContacts(scene_, picker_->bulletMesh()));
}

QString GraspDocument::openMesh(const QString& path, scene::MeshPtr mesh, double unitScale) {
    scene::Scene s;
    s.object.meshPath = QFileInfo(path).absoluteFilePath().toStdString();
    s.object.unitScale = unitScale;
    // Resting on the table: the lowest point at z = 0.
    s.object.worldFromObject.translation() = Eigen::Vector3d(0, 0, -mesh->boundsMin.z());
    setScene(s, std::move(mesh), QString());
    QString error;
    if (autoPlaceContacts(&error)) return {};
    clearContacts();  // no grasp rather than the default scene's contacts on another object
    return tr("no contacts were placed automatically (%1): place three with Place Contacts")
        .arg(error);
}

void GraspDocument::setScene(const scene::Scene& s, scene::MeshPtr mesh, const QString& path) {
    rebuildSceneServices(s, mesh);  // may throw: then nothing has changed
    scene_ = s;
    mesh_ = std::move(mesh);
    path_ = path;
    placed_ = 3;
    worldFromObject_ = scene_.object.worldFromObject;
    loadHand(scene_, path_);
    rebuildTracker();
    emit sceneReplaced();
    emit handReplaced();
}

void GraspDocument::rebuildSceneServices(const scene::Scene& s, const scene::MeshPtr& mesh) {
    // Built first and swapped in after: a scene the collision world refuses
    // (it throws) leaves the document as it was.
    std::unique_ptr<scene::RayPicker> picker;
    std::unique_ptr<scene::CollisionWorld> world;
    scene::MassProperties mass;
    scene::BulletMeshPtr bullet;
    if (mesh) {
        bullet = std::make_shared<const scene::BulletMesh>(mesh);
        picker = std::make_unique<scene::RayPicker>(bullet);
        world = std::make_unique<scene::CollisionWorld>(bullet, s.environment, s.fingers);
        mass = scene::computeMassProperties(*mesh);
    }
    massProperties_ = mass;
    bullet_ = std::move(bullet);
    if (hand_) hand_->setWorld(bullet_, s.environment);
    collisions_ = &noCollisions_;
    picker_ = std::move(picker);
    collisionWorld_ = std::move(world);
}

void GraspDocument::setScene(const scene::Scene& s) { setSceneAndMesh(s, mesh_); }

void GraspDocument::setSceneAndMesh(const scene::Scene& s, scene::MeshPtr mesh) {
    const bool meshChanged = mesh != mesh_;
    const bool poseChanged = !s.object.worldFromObject.isApprox(scene_.object.worldFromObject);
    bool worldChanged = s.environment.hasTable != scene_.environment.hasTable ||
                        s.environment.tableHeight != scene_.environment.tableHeight ||
                        s.environment.boxes.size() != scene_.environment.boxes.size();
    for (std::size_t i = 0; !worldChanged && i < s.environment.boxes.size(); ++i) {
        // a box moved or resized, not only one more or fewer
        const scene::BoxDesc &a = s.environment.boxes[i], &b = scene_.environment.boxes[i];
        worldChanged =
            a.worldFromBox.matrix() != b.worldFromBox.matrix() || a.halfExtents != b.halfExtents;
    }
    bool fingersChanged = false;
    for (int i = 0; i < 3; ++i)
        fingersChanged |= s.fingers[i].capsuleRadius != scene_.fingers[i].capsuleRadius ||
                          s.fingers[i].capsuleLength != scene_.fingers[i].capsuleLength;
    if (meshChanged || worldChanged || fingersChanged)
        rebuildSceneServices(s, mesh);  // may throw: then nothing has changed
    updateHand(s);                      // before scene_ changes: it compares the hands
    scene_ = s;
    mesh_ = std::move(mesh);
    if (poseChanged) worldFromObject_ = scene_.object.worldFromObject;
    resizePending_ = resizePending_ || meshChanged;  // said once the view shows the new size
    rebuildTracker();
}

void GraspDocument::setUnitScale(double unitScale) {
    if (!std::isfinite(unitScale) || !(unitScale > 0))
        throw std::invalid_argument(
            //: a unit scale is metres per unit of the mesh file; %1 the number given
            tr("expected a finite unit scale > 0, got %1")
                .arg(QLocale().toString(unitScale))
                .toStdString());
    if (!mesh_) throw std::invalid_argument(tr("no object is open").toStdString());
    if (unitScale == scene_.object.unitScale) return;
    const scene::UnitChange next = scene::changeUnit(scene_, *mesh_, worldFromObject_, unitScale);
    if (tracker_) {
        // A grasp that could be computed stays computable, or the unit is refused.
        try {
            grasp::validatedNormals(scene::graspSpec(next.scene));
        } catch (const std::exception& e) {
            //: %1 why the grasp model refuses the rescaled contacts
            throw std::invalid_argument(tr("the grasp could not be computed at that size: %1")
                                            .arg(errorText(e))
                                            .toStdString());
        }
    }
    const Batch once(*this);
    setSceneAndMesh(next.scene, next.mesh);  // may throw: then nothing has changed
    setPose(next.worldFromObject);
}

Eigen::Vector3d GraspDocument::centreOfMassObject() const {
    return scene::objectCenterOfMass(scene_.object, massProperties_);
}

double GraspDocument::massKg() const { return scene::objectMass(scene_.object, massProperties_); }

grasp::Wrench GraspDocument::requiredWrench() const {
    // The fingers carry the weight at the current centre of mass, plus the external wrench.
    return scene::weightWrench(massKg(), worldFromObject_ * centreOfMassObject(),
                               scene_.environment.gravity, scene_.externalWrench);
}

grasp::Triple GraspDocument::tipsNow() const {
    grasp::Triple t;
    for (int i = 0; i < 3; ++i) t[i] = worldFromObject_ * scene_.contacts[i].position;
    return t;
}

void GraspDocument::rebuildTracker() {
    tracker_.reset();
    graspProblem_ = Text();
    if (placed_ == 3) {
        const grasp::GraspSpec spec = scene::graspSpec(scene_);
        try {
            tracker_ = std::make_unique<grasp::GraspTracker>(spec);
            if (!tracker_->initial().feasible) graspProblem_ = tracker_->initial().reason;
        } catch (const grasp::InputError& e) {
            graspProblem_ = e.text();
        } catch (const std::exception& e) {
            graspProblem_ = Text(std::string(e.what()));
        }
    }
    emit graspRebuilt();
    recompute();
}

int GraspDocument::forceDecimals(const grasp::ForceSolution& s) {
    double largest = std::abs(s.k);
    for (int j = 0; j < 3; ++j)
        largest = std::max({largest, s.finalForce[j].norm(), s.manipulationForce[j].norm()});
    return largest > 0 && std::isfinite(largest)
               ? std::clamp(2 - int(std::floor(std::log10(largest))), 3, 9)
               : 3;
}

QString GraspDocument::graspError() const {
    if (placed_ < 3) return tr("Place %n more contact(s) on the object", nullptr, 3 - placed_);
    return toQt(graspProblem_);
}

GraspDocument::Batch::Batch(GraspDocument& doc) : doc_(doc) { ++doc_.batch_; }

GraspDocument::Batch::~Batch() {
    if (--doc_.batch_ == 0 && doc_.recomputePending_) {
        doc_.recomputePending_ = false;
        doc_.recompute();
    }
}

void GraspDocument::recompute() {
    if (batch_ > 0) {  // once, at the end of the batch
        recomputePending_ = true;
        return;
    }
    if (hasSolution())
        tracker_->update(tipsNow(), requiredWrench(), solution_);
    else
        solution_ = grasp::ForceSolution{};
    collisions_ = &noCollisions_;
    if (collisionWorld_ && placed_ == 3)
        collisions_ =
            &collisionWorld_->query(worldFromObject_, scene::fingerPoses(scene_, worldFromObject_));
    followHand();  // the hand's links take the capsules' place
    refreshView();
    emit solutionChanged();
    if (resizePending_) {
        resizePending_ = false;
        emit objectResized();
    }
}

void GraspDocument::setPose(const Eigen::Isometry3d& p) {
    worldFromObject_ = p;
    recompute();
}

void GraspDocument::translate(const Eigen::Vector3d& d) {
    Eigen::Isometry3d p = worldFromObject_;
    p.pretranslate(d);
    setPose(p);
}

void GraspDocument::rotateAboutCentre(const Eigen::Vector3d& axis, double angle) {
    const Eigen::Vector3d c = worldFromObject_ * centreOfMassObject();
    Eigen::Isometry3d p = Eigen::Translation3d(c) * Eigen::AngleAxisd(angle, axis.normalized()) *
                          Eigen::Translation3d(-c) * worldFromObject_;
    setPose(p);
}

void GraspDocument::resetPose() { setPose(scene_.object.worldFromObject); }

void GraspDocument::setContact(int finger, const grasp::Contact& c) {
    if (finger < 0 || finger > 2) return;
    scene_.contacts[finger] = c;
    placed_ = std::max(placed_, finger + 1);
    // Contacts are placed on the object as it stands: that pose becomes the initial grasp.
    scene_.object.worldFromObject = worldFromObject_;
    rebuildTracker();
}

void GraspDocument::clearContacts() {
    placed_ = 0;
    emit contactsCleared();
    rebuildTracker();
}

std::optional<grasp::Contact> GraspDocument::pickSurface(const Eigen::Vector3d& o,
                                                         const Eigen::Vector3d& d) const {
    if (!picker_ || !(d.norm() > 0) || !o.allFinite() || !d.allFinite()) return std::nullopt;
    const Eigen::Isometry3d objectFromWorld = worldFromObject_.inverse();
    const auto hit = picker_->pick(objectFromWorld * o, objectFromWorld.linear() * d,
                                   scene::NormalMode::Smooth, scene_.object.creaseDeg());
    if (!hit) return std::nullopt;
    return grasp::Contact{hit->position, hit->normalInward};
}

bool GraspDocument::placeContact(int finger, const Eigen::Vector3d& o, const Eigen::Vector3d& d) {
    if (finger < 0 || finger > 2) return false;
    const auto contact = pickSurface(o, d);
    if (!contact) return false;
    setContact(finger, *contact);
    return true;
}

bool GraspDocument::autoPlaceContacts(QString* error) {
    if (!picker_ || !collisionWorld_) return false;
    scene::PlacementRequest request{scene_, worldFromObject_, centreOfMassObject(),
                                    requiredWrench()};
    const scene::PlacementOutcome found =
        scene::searchPlacement(request, *picker_, *collisionWorld_);
    if (!found.contacts) {
        if (error) *error = placementFailure(found);
        recompute();  // the search reused the collision world's buffer
        return false;
    }
    scene_.contacts = *found.contacts;
    placed_ = 3;
    scene_.object.worldFromObject = worldFromObject_;
    rebuildTracker();
    return true;
}

QString GraspDocument::placementFailure(const scene::PlacementOutcome& o) {
    if (o.tried == 0)
        //: automatic placement; %1 the number of planes tried
        return tr("in each of the %1 planes tried a ray misses the object").arg(o.missed);
    const QString first =
        o.firstCollision ? collisionText(*o.firstCollision) : toQt(o.firstInfeasible);
    //: automatic placement; %1 placements tried, %2 of them infeasible, %3 colliding, %4 the first
    //: problem met
    return tr("none of the %1 placements tried works: %2 have no feasible grasp, %3 collide "
              "(first: %4)")
        .arg(o.tried)
        .arg(o.infeasible)
        .arg(o.colliding)
        .arg(first);
}

void GraspDocument::setFriction(const grasp::Friction& f) {
    scene_.friction = f;
    rebuildTracker();
}

void GraspDocument::setViewOptions(const ViewOptions& o) {
    view_.options = o;
    refreshOverlay();
    emit viewChanged();
}

void GraspDocument::setQualityMap(const QualityMapItem& map) {
    view_.qualityMap = map;
    emit viewChanged();
}

void GraspDocument::setGraspPreview(const GraspPreviewItem& preview) {
    view_.preview = preview;
    emit viewChanged();
}

void GraspDocument::retranslate() {
    overlayValid_ = false;
    refreshOverlay();
    emit viewChanged();
}

void GraspDocument::setOverlayScale(double scale) {
    if (scale == overlayScale_ || !(scale > 0)) return;
    overlayScale_ = scale;
    overlayValid_ = false;
    refreshOverlay();
    emit viewChanged();
}

void GraspDocument::setViewSize(QSize size) {
    if (size == viewSize_ || size.isEmpty()) return;
    viewSize_ = size;
    overlayValid_ = false;
    refreshOverlay();
    emit viewChanged();
}

void GraspDocument::refreshView() {
    buildViewState({scene_, mesh_, worldFromObject_, placed_, hasSolution() ? &solution_ : nullptr,
                    *collisions_},
                   view_);
    if (hand_)
        hand_->fillView(view_.hand);
    else
        view_.hand.shown = false;
    view_.creaseDeg = scene_.object.creaseDeg();
    refreshOverlay();
    emit viewChanged();
}

QString GraspDocument::bodyName(const scene::BodyId& b) {
    switch (b.kind) {
        case scene::BodyKind::Object:
            return tr("the object");
        case scene::BodyKind::Table:
            return tr("the table");
        case scene::BodyKind::Box:
            return tr("box %1").arg(b.index);
        case scene::BodyKind::Finger:
            return tr("finger %1").arg(b.index);
        case scene::BodyKind::HandLink:
            return tr("a link of the hand");
    }
    return {};
}

scene::CollisionPair GraspDocument::fingerFirst(scene::CollisionPair c) {
    if (c.b.kind == scene::BodyKind::Finger && c.a.kind != scene::BodyKind::Finger)
        std::swap(c.a, c.b);
    return c;
}

QString GraspDocument::collisionText(const scene::CollisionPair& pair) {
    const scene::CollisionPair c =
        fingerFirst(pair);  // "Finger 1 collides with box 1", not the other way
    const QString a = bodyName(c.a), b = bodyName(c.b);
    //: %1 and %2 are bodies such as "finger 3" and "the table"; %3 the penetration depth
    return tr("%1 collides with %2 (%3 mm deep)")
        .arg(a.left(1).toUpper() + a.mid(1), b)
        .arg(QLocale().toString(c.depth * 1e3, 'f', 1));
}

QString GraspDocument::failureText() const {
    if (!hasSolution()) return graspError();
    return toQt(grasp::explainFailure(solution_, tracker_->spec()));
}

QString GraspDocument::bannerText() const {
    // What the Results panel and the status bar say, as a sentence.
    const QString why = hasSolution() && !collisions_->empty()
                            ? describeCollision(collisions_->front())
                            : failureText();
    return why.left(1).toUpper() + why.mid(1);
}

void GraspDocument::refreshOverlay() {
    // The fingers' number labels: sized as the legend's text, larger in projector mode.
    view_.labelPixels =
        float(overlayScale_ * std::max(18, std::min(viewSize_.height(), viewSize_.width()) / 28));
    OverlayText text = OverlayText::of(*this);
    if (overlayValid_ && text == overlay_) return;
    overlay_ = std::move(text);
    overlayValid_ = true;
    view_.legend.image = paintLegend(overlay_.legend, viewSize_, overlayScale_);
    ++view_.legend.version;
    view_.banner.image = paintBanner(overlay_.banner, viewSize_, overlayScale_);
    ++view_.banner.version;
}

}  // namespace trigrasp::widgets
