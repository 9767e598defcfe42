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
    std::vector<Eigen::Vector3d> vertexNormals;  ///< smoothed, outward, unit; one per vertex
    std::vector<std::array<std::uint32_t, 3>> triangles;  ///< counter-clockwise seen from outside
    Eigen::Vector3d boundsMin = Eigen::Vector3d::Zero();
    Eigen::Vector3d boundsMax = Eigen::Vector3d::Zero();
    bool watertight = false;  ///< closed, manifold, consistently wound (see MeshCleanup.h)

    Eigen::Vector3d faceNormal(std::size_t t) const;  ///< outward unit normal of triangle t
    double diagonal() const { return (boundsMax - boundsMin).norm(); }
};

using MeshPtr = std::shared_ptr<const TriangleMesh>;

}  // namespace trigrasp::scene
