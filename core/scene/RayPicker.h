// Contact picking: a ray against the object's triangle mesh (Bullet BVH ray
// test), refined in double precision on the triangle it hits. Everything is
// in the object frame; normals point into the object, ready for core/grasp.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <optional>

#include "grasp/GraspTypes.h"
#include "scene/BulletMesh.h"
#include "scene/SmoothNormals.h"

namespace trigrasp::scene {

enum class NormalMode { Flat, Smooth };

struct PickHit {
    Eigen::Vector3d position = Eigen::Vector3d::Zero();  ///< object frame, m
    Eigen::Vector3d normalInward =
        Eigen::Vector3d::UnitZ();  ///< unit, into the object (flat or smoothed)
    std::uint32_t triangle = 0;
    double distance = 0.0;  ///< from the ray origin, m
};

class RayPicker {
public:
    explicit RayPicker(BulletMeshPtr mesh);
    /// First surface point along the ray (either side of a triangle), or nullopt.
    /// Throws std::invalid_argument for a zero or non-finite direction or origin.
    /// Smooth normals keep creases sharper than CREASEDEG (SmoothNormals.h).
    std::optional<PickHit> pick(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction,
                                NormalMode mode = NormalMode::Flat,
                                double creaseDeg = kDefaultCreaseDeg) const;
    const BulletMesh& bulletMesh() const { return *mesh_; }

private:
    BulletMeshPtr mesh_;
    SmoothNormals normals_;
};

/// Three contacts 120 degrees apart around the line through CENTER along AXIS
/// (object frame): in the plane through CENTER normal to AXIS, rays come from
/// outside the object toward that line, the first hit of each is a contact.
/// PHASE turns the first ray about AXIS from the reference direction (x, or y
/// when AXIS is along x). Throws std::runtime_error when a ray misses.
std::array<grasp::Contact, 3> autoPlaceContacts(const RayPicker& picker,
                                                const Eigen::Vector3d& center,
                                                const Eigen::Vector3d& axis, double phaseRad = 0.0,
                                                NormalMode mode = NormalMode::Flat,
                                                double creaseDeg = kDefaultCreaseDeg);

}  // namespace trigrasp::scene
