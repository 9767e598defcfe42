// Mass properties of a uniform solid bounded by a triangle mesh, by the
// divergence theorem (a signed tetrahedron per triangle), and the weight
// wrench that follows from them (docs/algorithm.md).
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "grasp/GraspTypes.h"
#include "scene/Mesh.h"
#include "scene/Scene.h"

namespace trigrasp::scene {

struct MassProperties {
    double volume = 0.0;                                     ///< m^3
    Eigen::Vector3d centerOfMass = Eigen::Vector3d::Zero();  ///< object frame, m
    /// Inertia tensor about the centre of mass for density 1 kg/m^3 (kg m^2);
    /// scale by the density for a real object.
    Eigen::Matrix3d inertiaUnitDensity = Eigen::Matrix3d::Zero();
    bool watertight = false;
    /// False when the surface encloses no volume: then centerOfMass is only
    /// the bounding-box centre (a stand-in, not a centre of mass) and the
    /// inertia is zero; show neither as computed.
    bool enclosesVolume = false;
    /// Why the numbers may not describe a solid (open, non-manifold, no volume).
    std::vector<Text> warnings;

    Eigen::Matrix3d inertia(double densityKgPerM3) const {
        return densityKgPerM3 * inertiaUnitDensity;
    }
};

MassProperties computeMassProperties(const TriangleMesh& mesh);

/// The warning computeMassProperties gives for a mesh that is not watertight
/// (the first of its warnings then).
Text notClosedWarning();

/// Default density when a scene gives neither mass nor density (water).
inline constexpr double kDefaultDensityKgPerM3 = 1000.0;

/// The object's mass: mass_kg if given, else density (or the default) times the volume.
double objectMass(const ObjectDesc& object, const MassProperties& props);
/// Centre of mass in the object frame: the scene's override, else computed.
Eigen::Vector3d objectCenterOfMass(const ObjectDesc& object, const MassProperties& props);

/// Fe = [F; M] the fingers must apply: F = -m g + F_user, M = -x_c x (m g) + M_user,
/// everything in one frame (x_c and the moment about that frame's origin).
grasp::Wrench weightWrench(double massKg, const Eigen::Vector3d& centerOfMass,
                           const Eigen::Vector3d& gravity,
                           const grasp::Wrench& userWrench = grasp::Wrench::Zero());

/// The scene's wrench in the world frame: the object at its pose, weight plus external wrench.
grasp::Wrench sceneWrenchWorld(const Scene& scene, const MassProperties& props);

}  // namespace trigrasp::scene
