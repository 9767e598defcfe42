#include "scene/BulletBodies.h"

#include <algorithm>
#include <stdexcept>

#include "scene/BulletConvert.h"

namespace trigrasp::scene::bullet {

void BulletBodies::add(btCollisionObject& o, btCollisionShape* shape, BodyKind kind, int index,
                       int group, int mask) {
    o.setCollisionShape(shape);
    o.setUserIndex(static_cast<int>(kind));
    o.setUserIndex2(index);
    world.addCollisionObject(&o, group, mask);
}

void BulletBodies::addBoxes(const EnvironmentDesc& env, int group, int mask) {
    for (std::size_t i = 0; i < env.boxes.size(); ++i) {
        const Eigen::Vector3d h = env.boxes[i].halfExtents;
        if (!(h.minCoeff() > 0))
            throw std::invalid_argument("environment.boxes: expected positive half extents");
        boxShapes.push_back(std::make_unique<btBoxShape>(toBt(h)));
        boxShapes.back()->setMargin(static_cast<btScalar>(std::min(1e-3, 0.1 * h.minCoeff())));
        boxes.push_back(std::make_unique<btCollisionObject>());
        add(*boxes.back(), boxShapes.back().get(), BodyKind::Box, static_cast<int>(i + 1), group,
            mask);
    }
}

void BulletBodies::placeEnvironment(const EnvironmentDesc& env,
                                    const Eigen::Isometry3d& objectFromWorld) {
    Eigen::Isometry3d tableWorld = Eigen::Isometry3d::Identity();
    tableWorld.translation().z() = env.tableHeight;
    table.setWorldTransform(toBt(objectFromWorld * tableWorld));
    for (std::size_t i = 0; i < boxes.size(); ++i)
        boxes[i]->setWorldTransform(toBt(objectFromWorld * env.boxes[i].worldFromBox));
}

void BulletBodies::detect() {
    for (int i = 0; i < dispatcher.getNumManifolds(); ++i)
        dispatcher.getManifoldByIndexInternal(i)->clearManifold();
    world.performDiscreteCollisionDetection();
}

void BulletBodies::removeAll() {
    for (int i = world.getNumCollisionObjects() - 1; i >= 0; --i)
        world.removeCollisionObject(world.getCollisionObjectArray()[i]);
}

}  // namespace trigrasp::scene::bullet
