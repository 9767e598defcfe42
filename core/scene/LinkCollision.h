// Collision checks of a hand's links (Bullet) against the object's mesh, the
// table and the boxes: one convex shape per collision element of a link
// (box, cylinder, sphere, or the convex hull of a mesh). Like CollisionWorld
// it works in the object frame, so the object's tree stays put and the links
// and the surroundings move by the inverse pose. Each fingertip's own
// contact is not a collision: a tip sphere rests on the object there. Links
// are not checked against each other (a hand's neighbouring links touch at
// their joints by design).
#pragma once

#include <Eigen/Geometry>
#include <array>
#include <memory>
#include <vector>

#include "scene/CollisionWorld.h"

namespace trigrasp::scene {

/// One collision element of a link, in the link's frame.
struct LinkShape {
    enum class Kind { Box, Cylinder, Sphere, Hull };
    int link = 0;  ///< the caller's link index: the pair's BodyId index
    Kind kind = Kind::Box;
    Eigen::Isometry3d linkFromShape = Eigen::Isometry3d::Identity();
    Eigen::Vector3d halfExtents = Eigen::Vector3d::Zero();  ///< box
    double radius = 0.0;                                    ///< cylinder (about z), sphere
    double length = 0.0;                                    ///< cylinder, along z, centred
    std::vector<Eigen::Vector3d> points;                    ///< hull, shape frame, metres
};

/// A fingertip that rests on its contact: pairs of LINK with the object whose
/// point on the object lies within REACH of CONTACTWORLD are not reported.
struct TipContact {
    int link = -1;  ///< -1: none
    Eigen::Vector3d contactWorld = Eigen::Vector3d::Zero();
    double reach = 0.0;  ///< m
};

class LinkCollisions {
public:
    /// Throws std::invalid_argument for a shape with no volume (a box, cylinder
    /// or sphere of size 0, a hull with fewer than 4 points).
    LinkCollisions(BulletMeshPtr object, const EnvironmentDesc& environment,
                   const std::vector<LinkShape>& shapes, CollisionSettings settings = {});
    ~LinkCollisions();
    LinkCollisions(const LinkCollisions&) = delete;
    LinkCollisions& operator=(const LinkCollisions&) = delete;

    /// Pairs {HandLink link, Object | Table | Box} deeper than the touch
    /// tolerance, at most one per link and body (its deepest point), for the
    /// object at WORLDFROMOBJECT and each link at WORLDFROMLINK[link].
    /// Against the object's mesh Bullet measures each triangle on its own: the
    /// depth is the deepest triangle's, which can be less than the element's
    /// depth in the solid (never more). The buffer is reused by the next query; the query allocates
    /// nothing of its own.
    const std::vector<CollisionPair>& query(const Eigen::Isometry3d& worldFromObject,
                                            const std::vector<Eigen::Isometry3d>& worldFromLink,
                                            const std::array<TipContact, 3>& tips);

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace trigrasp::scene
