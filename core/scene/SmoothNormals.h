// Crease-aware smooth normals of a triangle mesh (docs/meshes.md, "Smooth
// normals"). The normal at a corner of a triangle is the corner-angle
// weighted mean of the normals of the triangles around that vertex that
// leave this triangle's normal by at most the crease angle; triangles across
// a crease (a can's rim, a box's edge, a mug's bottom) do not lean it. A
// corner whose triangles all lie in this triangle's plane takes the face
// normal exactly, so a point on a flat face gets the face normal. The view's
// shading and the picker's smooth normals both come from here.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "scene/Mesh.h"

namespace trigrasp::scene {

/// The default crease angle, degrees: two triangles meeting at more than
/// this are a crease. Above the facet angles of the bundled curved shapes
/// (7.5 degrees on the sphere, 18 on the torus's tube, 22.5 on the mug's
/// handle), below their real edges (the box's and the bracket's 90, a can's
/// rim, the screwdriver's chamfers of 35 degrees and more).
inline constexpr double kDefaultCreaseDeg = 30.0;

/// Normals that differ by less than this angle (radians) lie in one plane:
/// the rounding of single-precision mesh files leaves coplanar triangles
/// about 1e-7 apart.
inline constexpr double kCoplanarRad = 1e-5;

/// True when DEG is a usable crease angle: finite, 0 to 180 degrees.
bool validCreaseAngle(double deg);

class SmoothNormals {
public:
    /// Builds the vertex-to-triangle table once (linear in the mesh size).
    explicit SmoothNormals(MeshPtr mesh);

    /// Outward unit normal at corner C (0..2) of triangle T.
    Eigen::Vector3d corner(std::uint32_t t, int c, double creaseDeg = kDefaultCreaseDeg) const;
    /// Outward unit normal at barycentrics (u, v) of triangle T (weights
    /// 1 - u - v, u, v on its corners 0, 1, 2).
    Eigen::Vector3d at(std::uint32_t t, double u, double v,
                       double creaseDeg = kDefaultCreaseDeg) const;
    const Eigen::Vector3d& face(std::uint32_t t) const { return faceNormals_[t]; }
    const TriangleMesh& mesh() const { return *mesh_; }

private:
    /// Corner normal and whether every contributing triangle is coplanar.
    Eigen::Vector3d cornerSum(std::uint32_t t, int c, double creaseCos, bool& flat) const;

    MeshPtr mesh_;
    std::vector<Eigen::Vector3d> faceNormals_;
    std::vector<double> cornerAngles_;     ///< 3 per triangle, radians
    std::vector<std::uint32_t> start_;     ///< per vertex, into incident_; one more at the end
    std::vector<std::uint32_t> incident_;  ///< 3 * triangle + corner, grouped by vertex
};

}  // namespace trigrasp::scene
