#include "scene/CollisionWorld.h"

#include <btBulletCollisionCommon.h>

#include <cmath>
#include <stdexcept>

#include "scene/BulletBodies.h"
#include "scene/BulletConvert.h"
#include "scene/Distance.h"

namespace trigrasp::scene {
namespace {

using bullet::bodyOf;
using bullet::fromBt;
using bullet::toBt;

enum Group : int { kObjectGroup = 1, kEnvGroup = 2, kFingerGroup = 4 };

/// Pose of a z-axis capsule whose rounded end touches TIP and which runs along OUTWARD.
Eigen::Isometry3d capsulePose(const FingerPose& f, double radius, double segment) {
    Eigen::Isometry3d p = Eigen::Isometry3d::Identity();
    const Eigen::Vector3d out = f.outward.normalized();
    p.linear() =
        Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), out).toRotationMatrix();
    p.translation() = f.tip + (radius + 0.5 * segment) * out;
    return p;
}

}  // namespace

std::string describe(BodyId body) {
    switch (body.kind) {
        case BodyKind::Object:
            return "object";
        case BodyKind::Table:
            return "table";
        case BodyKind::Box:
            return "box " + std::to_string(body.index);
        case BodyKind::Finger:
            return "finger " + std::to_string(body.index);
        case BodyKind::HandLink:
            return "hand link " + std::to_string(body.index);
    }
    return "?";
}

struct CollisionWorld::Impl {
    BulletMeshPtr mesh;
    CollisionSettings settings;
    EnvironmentDesc env;
    std::array<FingerDesc, 3> fingerDesc;
    bullet::BulletBodies bt;
    std::array<std::unique_ptr<btCapsuleShapeZ>, 3> capsuleShapes;
    std::array<btCollisionObject, 3> capsules;
    std::array<Eigen::Vector3d, 3> tipsObject{};
    std::vector<CollisionPair> pairs;
    bool exact = true;
    bool bulletNeeded = true;  ///< exact method: only boxes go through Bullet

    /// Core segment of finger I (the capsule without its rounded ends) for a tip and outward
    /// direction.
    void core(int i, const Eigen::Vector3d& tip, const Eigen::Vector3d& outward,
              Eigen::Vector3d& p0, Eigen::Vector3d& p1) const {
        const FingerDesc& d = fingerDesc[i];
        const Eigen::Vector3d out = outward.normalized();
        p0 = tip + d.capsuleRadius * out;
        p1 = tip + (d.capsuleLength - d.capsuleRadius) * out;
    }

    /// Finger I against the object, in the object frame: the deepest triangle
    /// that is not the finger's own contact; a capsule whose core crosses no
    /// triangle but lies inside the closed surface is buried (depth: radius
    /// plus the core's distance to the surface).
    void fingerObject(int i, const Eigen::Vector3d& tip, const Eigen::Vector3d& outward,
                      const Eigen::Isometry3d& worldFromObject) {
        const MeshTree& tree = mesh->tree();
        const double r = fingerDesc[i].capsuleRadius, tol = settings.touchToleranceM;
        Eigen::Vector3d p0, p1;
        core(i, tip, outward, p0, p1);
        if (geom::segmentBoxDistanceSquared(p0, p1 - p0, tree.lo(), tree.hi()) > r * r) return;
        double best = 0;
        Eigen::Vector3d bestPoint = Eigen::Vector3d::Zero();
        bool crossed = false;
        tree.forEachNearSegment(p0, p1, r, [&](const MeshTree::Tri& t) {
            const geom::SegmentTriangle st = geom::segmentTriangle(p0, p1, t.a, t.b, t.c);
            const bool crossing = st.distance == 0;
            crossed = crossed || crossing;
            const double depth = crossing ? r + st.coreDepth : r - st.distance;
            if (depth <= tol || depth <= best) return;
            if ((st.onTriangle - tip).norm() < r && depth < 0.5 * r) return;  // its own contact
            best = depth;
            bestPoint = st.onTriangle;
        });
        if (!crossed && mesh->mesh().watertight && tree.contains(p1)) {
            Eigen::Vector3d onSegment, onTriangle;
            const double depth = r + tree.nearestToSegment(p0, p1, onSegment, onTriangle);
            if (depth > best) best = depth, bestPoint = onTriangle;
        }
        if (best > 0)
            pairs.push_back({{BodyKind::Object, 0},
                             {BodyKind::Finger, i + 1},
                             best,
                             worldFromObject * bestPoint});
    }

    /// Fingers against the table and each other, in the world frame (capsules: exact, analytic).
    void fingersWorld(const std::array<FingerPose, 3>& fingers) {
        std::array<Eigen::Vector3d, 3> p0, p1;
        for (int i = 0; i < 3; ++i) core(i, fingers[i].tip, fingers[i].outward, p0[i], p1[i]);
        const double tol = settings.touchToleranceM;
        if (env.hasTable)
            for (int i = 0; i < 3; ++i) {
                const Eigen::Vector3d& low = p0[i].z() <= p1[i].z() ? p0[i] : p1[i];
                const double depth = env.tableHeight - (low.z() - fingerDesc[i].capsuleRadius);
                if (depth > tol)
                    pairs.push_back({{BodyKind::Table, 0},
                                     {BodyKind::Finger, i + 1},
                                     depth,
                                     Eigen::Vector3d(low.x(), low.y(), env.tableHeight)});
            }
        for (int i = 0; i < 3; ++i)
            for (int j = i + 1; j < 3; ++j) {
                Eigen::Vector3d ci, cj;
                const double d =
                    std::sqrt(geom::closestSegmentSegment(p0[i], p1[i], p0[j], p1[j], ci, cj));
                const double ri = fingerDesc[i].capsuleRadius,
                             depth = ri + fingerDesc[j].capsuleRadius - d;
                if (depth > tol)
                    pairs.push_back({{BodyKind::Finger, i + 1},
                                     {BodyKind::Finger, j + 1},
                                     depth,
                                     d > 0 ? Eigen::Vector3d(ci + ri * (cj - ci) / d) : ci});
            }
    }

    bool ownContact(const CollisionPair& p, const Eigen::Vector3d& onObject) const {
        const int finger = p.a.kind == BodyKind::Finger ? p.a.index : p.b.index;
        const double r = fingerDesc[finger - 1].capsuleRadius;
        return (onObject - tipsObject[finger - 1]).norm() < r && p.depth < 0.5 * r;
    }

    /// Boxes Bullet found no contact for but whose centre lies inside the
    /// closed object (ray parity): a box buried in the object crosses no
    /// triangle, so the convex-concave test cannot see it. Depth as for a
    /// buried finger: the box's smallest half extent plus its centre's
    /// distance to the surface.
    void buriedBoxes(const Eigen::Isometry3d& objectFromWorld,
                     const Eigen::Isometry3d& worldFromObject) {
        if (!mesh->mesh().watertight) return;
        for (std::size_t i = 0; i < env.boxes.size(); ++i) {
            const int index = static_cast<int>(i + 1);
            bool found = false;
            for (const auto& p : pairs)
                found = found || ((p.a.kind == BodyKind::Box && p.a.index == index &&
                                   p.b.kind == BodyKind::Object) ||
                                  (p.b.kind == BodyKind::Box && p.b.index == index &&
                                   p.a.kind == BodyKind::Object));
            const Eigen::Vector3d centre =
                objectFromWorld * env.boxes[i].worldFromBox.translation();
            if (found || !mesh->tree().contains(centre)) continue;
            Eigen::Vector3d onSegment, onTriangle;
            const double depth =
                env.boxes[i].halfExtents.minCoeff() +
                mesh->tree().nearestToSegment(centre, centre, onSegment, onTriangle);
            pairs.push_back({{BodyKind::Object, 0},
                             {BodyKind::Box, index},
                             depth,
                             worldFromObject * onTriangle});
        }
    }

    /// The lowest vertex against the table plane. The tree finds the same
    /// vertex a scan of all vertices would, looking only below the height at
    /// which a vertex could collide (with a margin far above rounding).
    void objectOnTable(const Eigen::Isometry3d& worldFromObject) {
        if (!env.hasTable) return;
        const auto& verts = mesh->mesh().vertices;
        const Eigen::RowVector3d zRow = worldFromObject.linear().row(2);
        const double cutoff =
            env.tableHeight - worldFromObject.translation().z() - settings.touchToleranceM;
        double lowest = 0;
        std::uint32_t at = 0;
        const double slack = 1e-9 * (1.0 + std::abs(cutoff) + mesh->mesh().diagonal());
        if (!mesh->tree().lowestBelow(zRow, cutoff + slack, lowest, at)) return;
        const double depth = env.tableHeight - (lowest + worldFromObject.translation().z());
        if (depth > settings.touchToleranceM)
            pairs.push_back(
                {{BodyKind::Object, 0}, {BodyKind::Table, 0}, depth, worldFromObject * verts[at]});
    }
};

CollisionWorld::CollisionWorld(BulletMeshPtr object, const EnvironmentDesc& environment,
                               const std::array<FingerDesc, 3>& fingers, CollisionSettings settings)
    : impl_(std::make_unique<Impl>()) {
    Impl& w = *impl_;
    if (!object) throw std::invalid_argument("CollisionWorld: expected an object mesh, got none");
    w.mesh = std::move(object);
    w.settings = settings;
    w.env = environment;
    w.fingerDesc = fingers;
    w.exact = settings.method == CollisionMethod::Exact;
    w.bulletNeeded = !w.exact || !environment.boxes.empty();
    // Exact: Bullet sees the object and the fingers against boxes only.
    const int fingerMask = w.exact ? kEnvGroup : kObjectGroup | kEnvGroup | kFingerGroup;
    w.bt.add(w.bt.object, w.mesh->shape(), BodyKind::Object, 0, kObjectGroup,
             w.exact ? kEnvGroup : kEnvGroup | kFingerGroup);
    if (environment.hasTable && !w.exact)
        w.bt.add(w.bt.table, &w.bt.tableShape, BodyKind::Table, 0, kEnvGroup, kFingerGroup);
    w.bt.addBoxes(environment, kEnvGroup, kObjectGroup | kFingerGroup);
    for (int i = 0; i < 3; ++i) {
        const double r = fingers[i].capsuleRadius, len = fingers[i].capsuleLength;
        if (!(r > 0) || !(len >= 2 * r))
            throw std::invalid_argument(
                "fingers[" + std::to_string(i) +
                "]: expected capsule_radius > 0 and capsule_length >= 2 * capsule_radius");
        w.capsuleShapes[i] = std::make_unique<btCapsuleShapeZ>(static_cast<btScalar>(r),
                                                               static_cast<btScalar>(len - 2 * r));
        w.bt.add(w.capsules[i], w.capsuleShapes[i].get(), BodyKind::Finger, i + 1, kFingerGroup,
                 fingerMask);
    }
    const std::size_t bodies = 2 + environment.boxes.size() + 3;
    w.pairs.reserve(bodies * bodies);
}

CollisionWorld::~CollisionWorld() { impl_->bt.removeAll(); }

const std::vector<CollisionPair>& CollisionWorld::query(const Eigen::Isometry3d& worldFromObject,
                                                        const std::array<FingerPose, 3>& fingers) {
    Impl& w = *impl_;
    w.pairs.clear();
    const Eigen::Isometry3d objectFromWorld = worldFromObject.inverse();
    w.bt.placeEnvironment(w.env, objectFromWorld);
    for (int i = 0; i < 3; ++i) {
        const FingerDesc& d = w.fingerDesc[i];
        const FingerPose local{objectFromWorld * fingers[i].tip,
                               objectFromWorld.linear() * fingers[i].outward};
        w.tipsObject[i] = local.tip;
        w.capsules[i].setWorldTransform(
            toBt(capsulePose(local, d.capsuleRadius, d.capsuleLength - 2 * d.capsuleRadius)));
    }
    w.objectOnTable(worldFromObject);
    if (w.exact) {
        for (int i = 0; i < 3; ++i)
            w.fingerObject(i, w.tipsObject[i], objectFromWorld.linear() * fingers[i].outward,
                           worldFromObject);
        w.fingersWorld(fingers);
    }
    if (!w.bulletNeeded) return w.pairs;
    w.bt.detect();

    for (int i = 0; i < w.bt.dispatcher.getNumManifolds(); ++i) {
        const btPersistentManifold* m = w.bt.dispatcher.getManifoldByIndexInternal(i);
        CollisionPair pair{bodyOf(m->getBody0()), bodyOf(m->getBody1()), 0.0, {}};
        const bool fingerObject =
            (pair.a.kind == BodyKind::Object) != (pair.b.kind == BodyKind::Object) &&
            (pair.a.kind == BodyKind::Finger || pair.b.kind == BodyKind::Finger);
        for (int k = 0; k < m->getNumContacts(); ++k) {
            const btManifoldPoint& pt = m->getContactPoint(k);
            CollisionPair candidate = pair;
            candidate.depth = -pt.getDistance();
            if (candidate.depth <= w.settings.touchToleranceM || candidate.depth <= pair.depth)
                continue;
            const btVector3& onObject =
                pair.a.kind == BodyKind::Object ? pt.m_positionWorldOnA : pt.m_positionWorldOnB;
            if (fingerObject && w.ownContact(candidate, fromBt(onObject))) continue;
            pair.depth = candidate.depth;
            pair.pointWorld = worldFromObject * fromBt(pt.m_positionWorldOnA);
        }
        if (pair.depth > 0) w.pairs.push_back(pair);
    }
    w.buriedBoxes(objectFromWorld, worldFromObject);
    return w.pairs;
}

std::array<FingerPose, 3> fingerPoses(const Scene& scene,
                                      const Eigen::Isometry3d& worldFromObject) {
    std::array<FingerPose, 3> f;
    for (int i = 0; i < 3; ++i) {
        f[i].tip = worldFromObject * scene.contacts[i].position;
        f[i].outward = -(worldFromObject.linear() * scene.contacts[i].normalInward).normalized();
    }
    return f;
}

}  // namespace trigrasp::scene
