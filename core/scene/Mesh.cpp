#include "scene/Mesh.h"

#include <Eigen/Geometry>

namespace trigrasp::scene {

Eigen::Vector3d TriangleMesh::faceNormal(std::size_t t) const {
    const auto& tri = triangles[t];
    const Eigen::Vector3d e1 = vertices[tri[1]] - vertices[tri[0]];
    const Eigen::Vector3d e2 = vertices[tri[2]] - vertices[tri[0]];
    return e1.cross(e2).normalized();
}

MeshPtr rescaledMesh(const TriangleMesh& mesh, double from, double to) {
    auto out = std::make_shared<TriangleMesh>(mesh);
    for (Eigen::Vector3d& v : out->vertices) v = rescaled(v, from, to);
    out->boundsMin = rescaled(mesh.boundsMin, from, to);
    out->boundsMax = rescaled(mesh.boundsMax, from, to);
    return out;
}

}  // namespace trigrasp::scene
