// Automatic contact placement that checks what it places: three contacts
// 120 degrees apart (autoPlaceContacts) in a series of planes and phases,
// each kept only when its grasp is feasible at the object's pose and no
// finger collides with anything; otherwise why none was (docs/meshes.md, "Automatic
// placement").
#pragma once

#include <Eigen/Geometry>
#include <array>
#include <optional>

#include "grasp/Text.h"
#include "scene/CollisionWorld.h"
#include "scene/RayPicker.h"
#include "scene/Scene.h"

namespace trigrasp::scene {

struct PlacementRequest {
    Scene scene;  ///< friction, fingers, environment; its contacts are replaced
    Eigen::Isometry3d worldFromObject =
        Eigen::Isometry3d::Identity();                       ///< the pose the grasp is checked at
    Eigen::Vector3d centreOfMass = Eigen::Vector3d::Zero();  ///< object frame
    grasp::Wrench requiredWrench = grasp::Wrench::Zero();    ///< world, about its origin
};

struct PlacementOutcome {
    std::optional<std::array<grasp::Contact, 3>> contacts;  ///< the first placement that works
    int tried = 0;                                          ///< placements whose three rays hit
    int missed = 0;                               ///< placements where a ray missed the object
    int infeasible = 0;                           ///< no feasible grasp (initial or at the pose)
    int colliding = 0;                            ///< a feasible grasp whose fingers collide
    std::optional<CollisionPair> firstCollision;  ///< the first colliding pair seen
    Text firstInfeasible;                         ///< the first reason a grasp was infeasible
};

/// Tries the plane through the centre of mass normal to the world's
/// vertical first (phase 0, what autoPlaceContacts gives), then other phases,
/// planes shifted along that axis and planes normal to the two horizontal
/// axes; returns the first whose grasp is feasible at the pose and collides
/// with nothing. WORLD is the scene's collision world (its object is the
/// picker's mesh).
PlacementOutcome searchPlacement(const PlacementRequest& request, const RayPicker& picker,
                                 CollisionWorld& world);

}  // namespace trigrasp::scene
