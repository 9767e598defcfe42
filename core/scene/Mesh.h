// An immutable triangle mesh in the object frame (metres after scaling),
// shared between the loader, the collision world and the renderer.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace trigrasp::scene {

struct TriangleMesh {
    std::vector<Eigen::Vector3d> vertices;
    std::vector<std::array<std::uint32_t, 3>> triangles;  ///< counter-clockwise seen from outside
    Eigen::Vector3d boundsMin = Eigen::Vector3d::Zero();
    Eigen::Vector3d boundsMax = Eigen::Vector3d::Zero();
    bool watertight = false;  ///< closed, manifold, consistently wound (see MeshCleanup.h)

    Eigen::Vector3d faceNormal(std::size_t t) const;  ///< outward unit normal of triangle t
    double diagonal() const { return (boundsMax - boundsMin).norm(); }
};

using MeshPtr = std::shared_ptr<const TriangleMesh>;

/// A length of the object frame in another unit: (v / FROM) * TO, where FROM
/// and TO are unit scales (file units to metres). Dividing first gives back
/// the file's own number, so a mesh rescaled from 0.01 to 0.0254 has, to the
/// last bit in nearly every coordinate, the vertices of the file loaded at 0.0254.
inline Eigen::Vector3d rescaled(const Eigen::Vector3d& v, double from, double to) {
    return (v / from) * to;
}

/// MESH with every vertex and its bounds rescaled (rescaled()); triangles,
/// normals and watertightness are those of MESH.
MeshPtr rescaledMesh(const TriangleMesh& mesh, double from, double to);

}  // namespace trigrasp::scene
