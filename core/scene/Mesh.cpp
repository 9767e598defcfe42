#include "scene/Mesh.h"

#include <Eigen/Geometry>

namespace trigrasp::scene {

Eigen::Vector3d TriangleMesh::faceNormal(std::size_t t) const {
    const auto& tri = triangles[t];
    const Eigen::Vector3d e1 = vertices[tri[1]] - vertices[tri[0]];
    const Eigen::Vector3d e2 = vertices[tri[2]] - vertices[tri[0]];
    return e1.cross(e2).normalized();
}

}  // namespace trigrasp::scene
