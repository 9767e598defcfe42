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

/// A corner whose smoothed normal leaves its face normal by more than 40
/// degrees is a crease: the edges of a box, the rim of a can.
inline constexpr double kCreaseCos = 0.766;  // cos 40 degrees

struct TriangleMesh {
    std::vector<Eigen::Vector3d> vertices;
    std::vector<Eigen::Vector3d> vertexNormals;  ///< smoothed, outward, unit; one per vertex
    std::vector<std::array<std::uint32_t, 3>> triangles;  ///< counter-clockwise seen from outside
    Eigen::Vector3d boundsMin = Eigen::Vector3d::Zero();
    Eigen::Vector3d boundsMax = Eigen::Vector3d::Zero();
    bool watertight = false;  ///< closed, manifold, consistently wound (see MeshCleanup.h)

    Eigen::Vector3d faceNormal(std::size_t t) const;  ///< outward unit normal of triangle t
    /// True when the corner at vertex VI of a face with unit normal FACE takes
    /// the smoothed vertex normal, false at a crease (kCreaseCos), where it
    /// takes the face normal. The view's shading and picked smooth normals
    /// follow this one rule, so a contact gets the normal the surface shows.
    bool smoothAt(const Eigen::Vector3d& face, std::uint32_t vi) const {
        return vertexNormals[vi].dot(face) >= kCreaseCos;
    }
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
