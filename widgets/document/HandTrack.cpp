#include "document/HandTrack.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include "scene/MeshLoader.h"
#include "viewport/Palette.h"

namespace trigrasp::widgets {
namespace {

QMatrix4x4 toQt(const Eigen::Affine3d& p) {
    QMatrix4x4 m;
    for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c) m(r, c) = float(p.matrix()(r, c));
    return m;
}

QVector3D toQt(const Eigen::Vector3d& v) { return {float(v.x()), float(v.y()), float(v.z())}; }

/// The unit primitive (or the mesh) of a geometry to the geometry's frame.
Eigen::Affine3d unitToGeometry(const hand::Geometry& g) {
    Eigen::Affine3d a = Eigen::Affine3d::Identity();
    switch (g.kind) {
        case hand::Geometry::Kind::Box:
            a.scale(0.5 * g.boxSize);
            break;
        case hand::Geometry::Kind::Cylinder:
            a.translate(Eigen::Vector3d(0, 0, -0.5 * g.length));
            a.scale(Eigen::Vector3d(g.radius, g.radius, g.length));
            break;
        case hand::Geometry::Kind::Sphere:
            a.scale(g.radius);
            break;
        case hand::Geometry::Kind::Mesh:
            a.scale(g.meshScale);
            break;
    }
    return a;
}

HandPart::Shape partShape(hand::Geometry::Kind k) {
    switch (k) {
        case hand::Geometry::Kind::Box:
            return HandPart::Shape::Box;
        case hand::Geometry::Kind::Cylinder:
            return HandPart::Shape::Cylinder;
        case hand::Geometry::Kind::Sphere:
            return HandPart::Shape::Sphere;
        case hand::Geometry::Kind::Mesh:
            break;
    }
    return HandPart::Shape::Mesh;
}

const QVector4D kLinkCollidingColor(0.95f, 0.25f, 0.2f, 1.0f);  ///< as the renderer's collisions

}  // namespace

HandTrack::HandTrack(const std::string& handPath)
    : path_(handPath), hand_(hand::loadHand(handPath)), frame_(hand_.model) {
    const hand::HandModel& m = hand_.model;
    linkNames_ = m.linkNames();
    linkFinger_.assign(linkNames_.size(), -1);
    std::vector<int> parent(linkNames_.size(), -1);
    for (const hand::Joint& j : m.joints()) {
        const int child = m.linkIndex(j.childLink);
        if (child < 0) continue;
        parent[std::size_t(child)] = m.linkIndex(j.parentLink);
        linkFinger_[std::size_t(child)] = j.finger;
    }
    // Parents come before their children: a link off every finger's own
    // chain (a fixed sensor on a distal link) belongs to its parent's finger.
    for (std::size_t l = 0; l < linkNames_.size(); ++l)
        if (linkFinger_[l] < 0 && parent[l] >= 0) linkFinger_[l] = linkFinger_[parent[l]];
    for (int i = 0; i < 3; ++i) tipLink_[i] = m.linkIndex(m.finger(i).tipLink);

    std::map<std::string, int> meshIndex;
    auto meshes = std::make_shared<std::vector<scene::MeshPtr>>();
    auto meshOf = [&](const std::string& path) {
        const auto [it, added] = meshIndex.emplace(path, int(meshes->size()));
        if (added) meshes->push_back(scene::loadMesh(path, 1.0).mesh);
        return it->second;
    };
    for (const hand::Geometry& g : m.visuals()) {
        visualLink_.push_back(m.linkIndex(g.link));
        visualMesh_.push_back(g.kind == hand::Geometry::Kind::Mesh ? meshOf(g.meshPath) : -1);
    }
    for (const hand::Geometry& g : m.collisions()) {
        scene::LinkShape s;
        s.link = m.linkIndex(g.link);
        s.linkFromShape = g.linkFromGeometry;
        switch (g.kind) {
            case hand::Geometry::Kind::Box:
                s.kind = scene::LinkShape::Kind::Box;
                s.halfExtents = 0.5 * g.boxSize;
                break;
            case hand::Geometry::Kind::Cylinder:
                s.kind = scene::LinkShape::Kind::Cylinder;
                s.radius = g.radius;
                s.length = g.length;
                break;
            case hand::Geometry::Kind::Sphere:
                s.kind = scene::LinkShape::Kind::Sphere;
                s.radius = g.radius;
                break;
            case hand::Geometry::Kind::Mesh: {
                s.kind = scene::LinkShape::Kind::Hull;
                const scene::MeshPtr& mesh = (*meshes)[std::size_t(meshOf(g.meshPath))];
                for (const Eigen::Vector3d& v : mesh->vertices)
                    s.points.push_back(v.cwiseProduct(g.meshScale));
                break;
            }
        }
        shapes_.push_back(std::move(s));
    }
    meshes_ = std::move(meshes);
    for (int q = 0; q < m.dof(); ++q) jointLink_.push_back(m.linkIndex(m.movingJoint(q).childLink));
    m.linkPoses(frame_.q, worldFromHand_, linkPoses_);
}

HandTrack::~HandTrack() = default;

void HandTrack::setWorld(scene::BulletMeshPtr object, const scene::EnvironmentDesc& environment) {
    collisions_ = &none_;
    world_.reset();
    if (!object) return;
    try {
        world_ = std::make_unique<scene::LinkCollisions>(object, environment, shapes_);
    } catch (const std::exception&) {
        world_.reset();  // a degenerate collision element: the hand is shown, not checked
    }
}

void HandTrack::restart() { fresh_ = true; }

void HandTrack::follow(const scene::Scene& scene, const Eigen::Isometry3d& worldFromHand,
                       const Eigen::Isometry3d& worldFromObject,
                       const grasp::ForceSolution* solution) {
    const hand::HandModel& m = hand_.model;
    worldFromHand_ = worldFromHand;
    if (fresh_) {
        frame_.q = m.neutralPose();  // once per scene, not per frame
        fresh_ = false;
    }
    bool finite = solution != nullptr;
    for (int i = 0; finite && i < 3; ++i) finite = solution->finalForce[i].allFinite();
    for (int i = 0; i < 3; ++i) {
        const grasp::Contact& c = scene.contacts[i];
        targets_[i] = worldFromObject *
                      hand::tipCentreForContact(c.position, c.normalInward, m.finger(i).radius);
        forces_[i] = finite ? solution->finalForce[i] : Eigen::Vector3d::Zero();
    }
    hand::trackHand(m, worldFromHand, targets_, forces_, frame_);
    m.linkPoses(frame_.q, worldFromHand, linkPoses_);
    collisions_ = &none_;
    if (!world_) return;
    std::array<scene::TipContact, 3> tips;
    for (int i = 0; i < 3; ++i)
        tips[i] = {tipLink_[i], worldFromObject * scene.contacts[i].position,
                   std::max(2.0 * m.finger(i).radius, 1e-3)};
    collisions_ = &world_->query(worldFromObject, linkPoses_, tips);
}

double HandTrack::torqueRatio(int qIndex) const {
    const auto& limit = hand_.model.movingJoint(qIndex).effortLimit;
    if (!limit || !(*limit > 0)) return std::numeric_limits<double>::quiet_NaN();
    return std::abs(frame_.torque[qIndex]) / *limit;
}

void HandTrack::fillView(HandView& out) const {
    const hand::HandModel& m = hand_.model;
    out.shown = true;
    out.meshes = meshes_;
    const auto& visuals = m.visuals();
    out.partCount = int(std::min<std::size_t>(visuals.size(), out.parts.size()));
    for (int i = 0; i < out.partCount; ++i) {
        const hand::Geometry& g = visuals[std::size_t(i)];
        const int link = visualLink_[std::size_t(i)];
        HandPart& p = out.parts[std::size_t(i)];
        p.shape = partShape(g.kind);
        p.mesh = visualMesh_[std::size_t(i)];
        p.finger = linkFinger_[std::size_t(link)];
        p.colliding = false;
        for (const scene::CollisionPair& c : *collisions_)
            p.colliding = p.colliding || c.a.index == link;
        const Eigen::Affine3d world =
            linkPoses_[std::size_t(link)] * g.linkFromGeometry * unitToGeometry(g);
        p.worldFromPart = toQt(world);
        const bool unreached = p.finger >= 0 && !frame_.fingers[p.finger].reached;
        p.color = p.colliding ? kLinkCollidingColor
                  : unreached ? palette::kOutOfReach.view.rgba()
                              : QVector4D(float(g.rgba[0]), float(g.rgba[1]), float(g.rgba[2]),
                                          float(g.rgba[3]));
    }
    out.jointCount = int(std::min<std::size_t>(jointLink_.size(), out.joints.size()));
    for (int q = 0; q < out.jointCount; ++q) {
        const Eigen::Isometry3d& at = linkPoses_[std::size_t(jointLink_[std::size_t(q)])];
        HandJointMark& j = out.joints[std::size_t(q)];
        j.position = toQt(at.translation());
        j.axis = toQt(at.linear() * m.movingJoint(q).axis);
        j.overLimit = overLimit(q);
    }
    double radius = 0;
    for (int i = 0; i < 3; ++i) {
        out.fingers[i] = {frame_.fingers[i].reached, toQt(frame_.fingers[i].tipCentre),
                          toQt(targets_[i])};
        radius = std::max(radius, m.finger(i).radius);
    }
    out.markRadius = float(radius > 0 ? radius : 0.006);
}

}  // namespace trigrasp::widgets
