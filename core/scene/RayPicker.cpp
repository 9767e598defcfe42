#include "scene/RayPicker.h"

#include <BulletCollision/CollisionShapes/btBvhTriangleMeshShape.h>
#include <BulletCollision/NarrowPhaseCollision/btRaycastCallback.h>

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace trigrasp::scene {
namespace {

class ClosestTriangle : public btTriangleRaycastCallback {
public:
    using btTriangleRaycastCallback::btTriangleRaycastCallback;
    int triangle = -1;
    btScalar reportHit(const btVector3&, btScalar fraction, int, int triangleIndex) override {
        if (fraction < m_hitFraction) triangle = triangleIndex;
        return fraction;  // keep the closest: Bullet narrows m_hitFraction to it
    }
};

btVector3 toBt(const Eigen::Vector3d& v) {
    return {static_cast<btScalar>(v.x()), static_cast<btScalar>(v.y()),
            static_cast<btScalar>(v.z())};
}

/// Ray parameter and barycentrics (u, v) of the ray's crossing with the
/// triangle's plane (Moller-Trumbore without the inside test: the BVH chose it).
bool crossing(const TriangleMesh& m, std::uint32_t t, const Eigen::Vector3d& o,
              const Eigen::Vector3d& d, double& dist, double& u, double& v) {
    const auto& tri = m.triangles[t];
    const Eigen::Vector3d a = m.vertices[tri[0]], e1 = m.vertices[tri[1]] - a,
                          e2 = m.vertices[tri[2]] - a;
    const Eigen::Vector3d p = d.cross(e2);
    const double det = e1.dot(p);
    if (std::abs(det) < 1e-300) return false;
    const Eigen::Vector3d s = o - a, q = s.cross(e1);
    u = s.dot(p) / det;
    v = d.dot(q) / det;
    dist = e2.dot(q) / det;
    return std::isfinite(dist);
}

}  // namespace

namespace {
BulletMeshPtr checked(BulletMeshPtr mesh) {
    if (!mesh) throw std::invalid_argument("RayPicker: expected a mesh, got none");
    return mesh;
}
}  // namespace

RayPicker::RayPicker(BulletMeshPtr mesh)
    : mesh_(checked(std::move(mesh))), normals_(mesh_->meshPtr()) {}

std::optional<PickHit> RayPicker::pick(const Eigen::Vector3d& origin,
                                       const Eigen::Vector3d& direction, NormalMode mode,
                                       double creaseDeg) const {
    if (!validCreaseAngle(creaseDeg))
        throw std::invalid_argument("pick crease angle: expected 0 to 180 degrees, got " +
                                    std::to_string(creaseDeg));
    if (!origin.allFinite())
        throw std::invalid_argument("pick origin: expected finite coordinates");
    if (!direction.allFinite() || direction.norm() == 0.0)
        throw std::invalid_argument("pick direction: expected a finite non-zero vector");
    const TriangleMesh& m = mesh_->mesh();
    const Eigen::Vector3d d = direction.normalized();
    const double reach = (origin - 0.5 * (m.boundsMin + m.boundsMax)).norm() + m.diagonal() + 1e-6;
    ClosestTriangle cb(toBt(origin), toBt(origin + reach * d));
    mesh_->shape()->performRaycast(&cb, cb.m_from, cb.m_to);
    if (cb.triangle < 0) return std::nullopt;

    PickHit hit;
    hit.triangle = static_cast<std::uint32_t>(cb.triangle);
    double dist = 0, u = 0, v = 0;
    if (!crossing(m, hit.triangle, origin, d, dist, u,
                  v)) {  // ray in the triangle's plane: trust Bullet
        dist = cb.m_hitFraction * reach;
        u = v = 1.0 / 3.0;
    }
    u = std::clamp(u, 0.0, 1.0);
    v = std::clamp(v, 0.0, 1.0 - u);
    hit.distance = std::max(dist, 0.0);
    hit.position = origin + hit.distance * d;
    const Eigen::Vector3d outward = mode == NormalMode::Smooth
                                        ? normals_.at(hit.triangle, u, v, creaseDeg)
                                        : m.faceNormal(hit.triangle);
    hit.normalInward = -outward;
    return hit;
}

std::array<grasp::Contact, 3> autoPlaceContacts(const RayPicker& picker,
                                                const Eigen::Vector3d& center,
                                                const Eigen::Vector3d& axis, double phaseRad,
                                                NormalMode mode, double creaseDeg) {
    if (!center.allFinite() || !axis.allFinite() || axis.norm() == 0.0 || !std::isfinite(phaseRad))
        throw std::invalid_argument(
            "automatic contacts: expected a finite centre, a non-zero axis and a finite phase");
    const Eigen::Vector3d a = axis.normalized();
    const Eigen::Vector3d ref =
        std::abs(a.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
    const Eigen::Vector3d u = (ref - ref.dot(a) * a).normalized(), w = a.cross(u);
    const TriangleMesh& m = picker.bulletMesh().mesh();
    const double far = (center - 0.5 * (m.boundsMin + m.boundsMax)).norm() + m.diagonal();
    std::array<grasp::Contact, 3> contacts;
    for (int k = 0; k < 3; ++k) {
        const double angle = phaseRad + 2.0 * std::numbers::pi * k / 3.0;
        const Eigen::Vector3d dir = std::cos(angle) * u + std::sin(angle) * w;
        const auto hit = picker.pick(center + far * dir, -dir, mode, creaseDeg);
        if (!hit)
            throw TextError(
                Text(TG_TEXT("trigrasp::scene",
                             "automatic contacts: the ray at %1 degrees misses the object"),
                     {std::to_string(angle * 180.0 / std::numbers::pi)}));
        contacts[k].position = hit->position;
        contacts[k].normalInward = hit->normalInward;
    }
    return contacts;
}

}  // namespace trigrasp::scene
