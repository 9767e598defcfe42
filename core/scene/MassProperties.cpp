#include "scene/MassProperties.h"

#include <Eigen/Geometry>
#include <cmath>

namespace trigrasp::scene {

Text notClosedWarning() {
    //: The origin cones: the volume is summed over cones from the origin to each triangle.
    return Text(TG_TEXT(
        "trigrasp::scene",
        "the mesh is not closed: volume, centre of mass and inertia are those of the surface "
        "closed by its origin cones, not of a solid"));
}

MassProperties computeMassProperties(const TriangleMesh& mesh) {
    MassProperties p;
    p.watertight = mesh.watertight;
    // Integrate about the bounding-box centre: small coordinates, little cancellation.
    const Eigen::Vector3d ref = 0.5 * (mesh.boundsMin + mesh.boundsMax);
    double sixV = 0.0;
    Eigen::Vector3d first = Eigen::Vector3d::Zero();   // 24 * integral of x
    Eigen::Matrix3d second = Eigen::Matrix3d::Zero();  // 120 * integral of x x^T
    for (const auto& t : mesh.triangles) {
        const Eigen::Vector3d a = mesh.vertices[t[0]] - ref, b = mesh.vertices[t[1]] - ref,
                              c = mesh.vertices[t[2]] - ref;
        const double det = a.dot(b.cross(c));  // 6 * signed volume of (0, a, b, c)
        const Eigen::Vector3d s = a + b + c;
        sixV += det;
        first += det * s;
        second +=
            det * (a * a.transpose() + b * b.transpose() + c * c.transpose() + s * s.transpose());
    }
    p.volume = sixV / 6.0;
    if (!mesh.watertight) p.warnings.push_back(notClosedWarning());
    if (!(std::abs(p.volume) > 0) || !std::isfinite(p.volume)) {
        p.warnings.push_back(Text(TG_TEXT(
            "trigrasp::scene", "the mesh encloses no volume: no centre of mass or inertia")));
        p.volume = 0.0;
        p.centerOfMass = ref;
        return p;
    }
    p.enclosesVolume = true;
    if (p.volume < 0)
        p.warnings.push_back(Text(
            TG_TEXT("trigrasp::scene", "the mesh encloses a negative volume: it is wound inward")));
    const Eigen::Vector3d comRel = first / (24.0 * p.volume);
    const Eigen::Matrix3d covRef = second / 120.0;  // integral of x x^T about ref
    const Eigen::Matrix3d cov = covRef - p.volume * comRel * comRel.transpose();  // about the COM
    p.centerOfMass = ref + comRel;
    p.inertiaUnitDensity = cov.trace() * Eigen::Matrix3d::Identity() - cov;
    return p;
}

double objectMass(const ObjectDesc& object, const MassProperties& props) {
    if (object.massKg) return *object.massKg;
    return object.densityKgPerM3.value_or(kDefaultDensityKgPerM3) * std::abs(props.volume);
}

Eigen::Vector3d objectCenterOfMass(const ObjectDesc& object, const MassProperties& props) {
    return object.centerOfMassOverride.value_or(props.centerOfMass);
}

grasp::Wrench weightWrench(double massKg, const Eigen::Vector3d& centerOfMass,
                           const Eigen::Vector3d& gravity, const grasp::Wrench& userWrench) {
    const Eigen::Vector3d weight = massKg * gravity;
    grasp::Wrench w;
    w.head<3>() = -weight + userWrench.head<3>();
    w.tail<3>() = -centerOfMass.cross(weight) + userWrench.tail<3>();
    return w;
}

grasp::Wrench sceneWrenchWorld(const Scene& scene, const MassProperties& props) {
    const Eigen::Vector3d comWorld =
        scene.object.worldFromObject * objectCenterOfMass(scene.object, props);
    return weightWrench(objectMass(scene.object, props), comWorld, scene.environment.gravity,
                        scene.externalWrench);
}

}  // namespace trigrasp::scene
