// The Bullet world both collision checkers build (CollisionWorld for the
// fingertip capsules, LinkCollisions for the hand's links): the object in its
// own frame, the table plane and the environment's boxes, and the bodies each
// checker adds. Internal to core/scene.
#pragma once

#include <btBulletCollisionCommon.h>

#include <Eigen/Geometry>
#include <memory>
#include <vector>

#include "scene/CollisionWorld.h"

namespace trigrasp::scene::bullet {

struct BulletBodies {
    btDefaultCollisionConfiguration config;
    btCollisionDispatcher dispatcher{&config};
    btDbvtBroadphase broadphase;
    btCollisionWorld world{&dispatcher, &broadphase, &config};
    btCollisionObject object;
    btStaticPlaneShape tableShape{btVector3(0, 0, 1), 0};
    btCollisionObject table;
    std::vector<std::unique_ptr<btBoxShape>> boxShapes;
    std::vector<std::unique_ptr<btCollisionObject>> boxes;

    /// Adds O with SHAPE; its user indices name the body (kind, index).
    void add(btCollisionObject& o, btCollisionShape* shape, BodyKind kind, int index, int group,
             int mask);
    /// The environment's boxes, numbered from 1; throws for a box of no size.
    void addBoxes(const EnvironmentDesc& env, int group, int mask);
    /// The table and the boxes in the object frame (the object stays put).
    void placeEnvironment(const EnvironmentDesc& env, const Eigen::Isometry3d& objectFromWorld);
    /// The narrow phase afresh: old contact points forgotten.
    void detect();
    /// Takes every body out of the world; the owner calls it before the
    /// bodies it added are destroyed.
    void removeAll();
};

inline BodyId bodyOf(const btCollisionObject* o) {
    return {static_cast<BodyKind>(o->getUserIndex()), o->getUserIndex2()};
}

}  // namespace trigrasp::scene::bullet
