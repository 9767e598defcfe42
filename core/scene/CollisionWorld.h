// Collision checks for the grasp scene (Bullet): the object's concave mesh,
// the table plane and boxes, one capsule per finger. The object moves; the
// world is evaluated in the object frame (the BVH of the mesh stays fixed, the
// table, boxes and fingers move by the inverse pose), which is the same
// geometry as moving the mesh and keeps the query cheap. Finger capsules are
// tested exactly (segment-triangle distance over the mesh's box tree, a ray
// parity test for a capsule buried inside), object-table by the lowest vertex;
// Bullet handles the boxes, and the same ray parity finds a box buried inside.
#pragma once

#include <Eigen/Geometry>
#include <array>
#include <memory>
#include <string>
#include <vector>

#include "scene/BulletMesh.h"
#include "scene/Scene.h"

namespace trigrasp::scene {

/// HandLink: a link of the scene's hand (LinkCollision.h), index its link index.
enum class BodyKind { Object, Table, Box, Finger, HandLink };

struct BodyId {
    BodyKind kind = BodyKind::Object;
    int index = 0;  ///< box index, or finger 1..3; 0 otherwise
    bool operator==(const BodyId&) const = default;
};

std::string describe(BodyId body);  ///< "object", "table", "box 2", "finger 1", "hand link 4"

struct CollisionPair {
    BodyId a, b;
    double depth = 0.0;                                    ///< penetration, m, > tolerance
    Eigen::Vector3d pointWorld = Eigen::Vector3d::Zero();  ///< deepest point found, on body a
};

/// A fingertip in the world frame and the direction its finger comes from.
struct FingerPose {
    Eigen::Vector3d tip = Eigen::Vector3d::Zero();
    Eigen::Vector3d outward = Eigen::Vector3d::UnitX();  ///< unit, out of the object at the contact
};

/// How the finger-object, finger-table and finger-finger pairs are computed.
enum class CollisionMethod {
    Exact,   ///< double precision over the mesh's box tree (MeshTree), analytic for the table and
             ///< fingers
    Bullet,  ///< Bullet's broadphase and narrowphase for every pair but object-table (the
             ///< reference)
};

struct CollisionSettings {
    /// Overlaps up to this depth count as touching (a resting object, a finger on its contact).
    double touchToleranceM = 2e-4;
    CollisionMethod method = CollisionMethod::Exact;
};

class CollisionWorld {
public:
    /// Object mesh (object frame, metres), environment and finger capsules from the scene.
    CollisionWorld(BulletMeshPtr object, const EnvironmentDesc& environment,
                   const std::array<FingerDesc, 3>& fingers, CollisionSettings settings = {});
    ~CollisionWorld();
    CollisionWorld(const CollisionWorld&) = delete;
    CollisionWorld& operator=(const CollisionWorld&) = delete;

    /// Every colliding pair for the object at WORLDFROMOBJECT and the fingers
    /// at their poses. The returned buffer is reused by the next query; the
    /// query allocates nothing of its own.
    const std::vector<CollisionPair>& query(const Eigen::Isometry3d& worldFromObject,
                                            const std::array<FingerPose, 3>& fingers);

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

/// Finger poses for the scene's contacts at the object's pose: the tip on the
/// contact, the finger along the outward normal.
std::array<FingerPose, 3> fingerPoses(const Scene& scene, const Eigen::Isometry3d& worldFromObject);

}  // namespace trigrasp::scene
