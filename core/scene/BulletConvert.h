// Eigen to Bullet and back (single precision), for the collision worlds.
#pragma once

#include <btBulletCollisionCommon.h>

#include <Eigen/Geometry>

namespace trigrasp::scene::bullet {

inline btVector3 toBt(const Eigen::Vector3d& v) {
    return {static_cast<btScalar>(v.x()), static_cast<btScalar>(v.y()),
            static_cast<btScalar>(v.z())};
}

inline Eigen::Vector3d fromBt(const btVector3& v) { return {v.x(), v.y(), v.z()}; }

inline btTransform toBt(const Eigen::Isometry3d& p) {
    const Eigen::Matrix3d r = p.linear();
    const btMatrix3x3 m(btScalar(r(0, 0)), btScalar(r(0, 1)), btScalar(r(0, 2)), btScalar(r(1, 0)),
                        btScalar(r(1, 1)), btScalar(r(1, 2)), btScalar(r(2, 0)), btScalar(r(2, 1)),
                        btScalar(r(2, 2)));
    return btTransform(m, toBt(p.translation()));
}

}  // namespace trigrasp::scene::bullet
