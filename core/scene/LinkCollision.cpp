#include "scene/LinkCollision.h"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "scene/BulletBodies.h"
#include "scene/BulletConvert.h"

namespace trigrasp::scene {
namespace {

enum Group : int { kObjectGroup = 1, kEnvGroup = 2, kLinkGroup = 8 };

using bullet::fromBt;
using bullet::toBt;

std::string shapeName(std::size_t i) { return "hand collision element " + std::to_string(i + 1); }

/// Bullet's shape for one element. Margins are kept well under the touch
/// tolerance's scale for small links (Bullet's default is 4 cm).
std::unique_ptr<btCollisionShape> makeShape(const LinkShape& s, std::size_t i) {
    switch (s.kind) {
        case LinkShape::Kind::Box: {
            if (!(s.halfExtents.minCoeff() > 0))
                throw std::invalid_argument(shapeName(i) + ": expected a box of positive size");
            auto b = std::make_unique<btBoxShape>(toBt(s.halfExtents));
            b->setMargin(btScalar(std::min(1e-4, 0.1 * s.halfExtents.minCoeff())));
            return b;
        }
        case LinkShape::Kind::Cylinder: {
            if (!(s.radius > 0) || !(s.length > 0))
                throw std::invalid_argument(shapeName(i) +
                                            ": expected a cylinder of positive radius and length");
            auto c = std::make_unique<btCylinderShapeZ>(
                btVector3(btScalar(s.radius), btScalar(s.radius), btScalar(0.5 * s.length)));
            c->setMargin(btScalar(std::min(1e-4, 0.1 * std::min(s.radius, 0.5 * s.length))));
            return c;
        }
        case LinkShape::Kind::Sphere:
            if (!(s.radius > 0))
                throw std::invalid_argument(shapeName(i) +
                                            ": expected a sphere of positive radius");
            return std::make_unique<btSphereShape>(btScalar(s.radius));
        case LinkShape::Kind::Hull: {
            if (s.points.size() < 4)
                throw std::invalid_argument(shapeName(i) +
                                            ": expected a mesh of at least 4 points");
            auto h = std::make_unique<btConvexHullShape>();
            for (const Eigen::Vector3d& p : s.points) h->addPoint(toBt(p), false);
            h->recalcLocalAabb();
            h->setMargin(btScalar(1e-4));
            return h;
        }
    }
    throw std::invalid_argument(shapeName(i) + ": unknown kind");
}

}  // namespace

struct LinkCollisions::Impl {
    BulletMeshPtr mesh;
    CollisionSettings settings;
    EnvironmentDesc env;
    bullet::BulletBodies bt;
    std::vector<LinkShape> shapes;  ///< without their points once built
    std::vector<std::unique_ptr<btCollisionShape>> linkShapes;
    std::vector<std::unique_ptr<btCollisionObject>> links;
    std::vector<CollisionPair> pairs;

    /// The pair of LINK and BODY, made when first met, deepened after.
    void record(BodyId link, BodyId body, double depth, const Eigen::Vector3d& pointWorld) {
        for (CollisionPair& p : pairs)
            if (p.a == link && p.b == body) {
                if (depth > p.depth) p.depth = depth, p.pointWorld = pointWorld;
                return;
            }
        pairs.push_back({link, body, depth, pointWorld});
    }

    /// Elements wholly inside the closed object cross no triangle, so the
    /// convex-concave test misses them: the element's origin inside the
    /// surface (ray parity) is a collision as deep as its distance to it.
    void buried(std::size_t i, const Eigen::Isometry3d& worldFromObject) {
        if (!mesh->mesh().watertight) return;
        const BodyId link{BodyKind::HandLink, shapes[i].link};
        for (const CollisionPair& p : pairs)
            if (p.a == link && p.b.kind == BodyKind::Object) return;
        const btVector3 o = links[i]->getWorldTransform().getOrigin();
        const Eigen::Vector3d centre = fromBt(o);
        if (!mesh->tree().contains(centre)) return;
        Eigen::Vector3d onSegment, onTriangle;
        const double depth = mesh->tree().nearestToSegment(centre, centre, onSegment, onTriangle);
        if (depth > settings.touchToleranceM)
            record(link, {BodyKind::Object, 0}, depth, worldFromObject * onTriangle);
    }
};

LinkCollisions::LinkCollisions(BulletMeshPtr object, const EnvironmentDesc& environment,
                               const std::vector<LinkShape>& shapes, CollisionSettings settings)
    : impl_(std::make_unique<Impl>()) {
    Impl& w = *impl_;
    if (!object) throw std::invalid_argument("LinkCollisions: expected an object mesh, got none");
    w.mesh = std::move(object);
    w.settings = settings;
    w.env = environment;
    w.bt.add(w.bt.object, w.mesh->shape(), BodyKind::Object, 0, kObjectGroup, kLinkGroup);
    if (environment.hasTable)
        w.bt.add(w.bt.table, &w.bt.tableShape, BodyKind::Table, 0, kEnvGroup, kLinkGroup);
    w.bt.addBoxes(environment, kEnvGroup, kLinkGroup);
    for (std::size_t i = 0; i < shapes.size(); ++i) {
        w.linkShapes.push_back(makeShape(shapes[i], i));
        w.links.push_back(std::make_unique<btCollisionObject>());
        w.bt.add(*w.links.back(), w.linkShapes.back().get(), BodyKind::HandLink, shapes[i].link,
                 kLinkGroup, kObjectGroup | kEnvGroup);
        LinkShape kept = shapes[i];
        kept.points = {};
        w.shapes.push_back(std::move(kept));
    }
    w.pairs.reserve(shapes.size() * (2 + environment.boxes.size()));
}

LinkCollisions::~LinkCollisions() { impl_->bt.removeAll(); }

const std::vector<CollisionPair>& LinkCollisions::query(
    const Eigen::Isometry3d& worldFromObject, const std::vector<Eigen::Isometry3d>& worldFromLink,
    const std::array<TipContact, 3>& tips) {
    Impl& w = *impl_;
    w.pairs.clear();
    const Eigen::Isometry3d objectFromWorld = worldFromObject.inverse();
    w.bt.placeEnvironment(w.env, objectFromWorld);
    for (std::size_t i = 0; i < w.links.size(); ++i) {
        const int link = w.shapes[i].link;
        if (link < 0 || std::size_t(link) >= worldFromLink.size()) continue;
        w.links[i]->setWorldTransform(
            toBt(objectFromWorld * worldFromLink[std::size_t(link)] * w.shapes[i].linkFromShape));
    }
    w.bt.detect();
    std::array<Eigen::Vector3d, 3> contactsObject;
    for (int f = 0; f < 3; ++f) contactsObject[f] = objectFromWorld * tips[f].contactWorld;

    for (int i = 0; i < w.bt.dispatcher.getNumManifolds(); ++i) {
        const btPersistentManifold* m = w.bt.dispatcher.getManifoldByIndexInternal(i);
        const btCollisionObject* b0 = m->getBody0();
        const bool linkFirst = b0->getUserIndex() == int(BodyKind::HandLink);
        const btCollisionObject* l = linkFirst ? b0 : m->getBody1();
        const btCollisionObject* o = linkFirst ? m->getBody1() : b0;
        const BodyId link{BodyKind::HandLink, l->getUserIndex2()};
        const BodyId body = bullet::bodyOf(o);
        for (int k = 0; k < m->getNumContacts(); ++k) {
            const btManifoldPoint& pt = m->getContactPoint(k);
            const double depth = -pt.getDistance();
            if (depth <= w.settings.touchToleranceM) continue;
            const Eigen::Vector3d onBody =
                fromBt(linkFirst ? pt.m_positionWorldOnB : pt.m_positionWorldOnA);
            bool own = false;
            if (body.kind == BodyKind::Object)
                for (int f = 0; f < 3; ++f)
                    own = own || (tips[f].link == link.index &&
                                  (onBody - contactsObject[f]).norm() < tips[f].reach);
            if (!own) w.record(link, body, depth, worldFromObject * onBody);
        }
    }
    for (std::size_t i = 0; i < w.links.size(); ++i) w.buried(i, worldFromObject);
    return w.pairs;
}

}  // namespace trigrasp::scene
