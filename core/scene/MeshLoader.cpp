#include "scene/MeshLoader.h"

#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <Eigen/Geometry>
#include <cmath>

namespace trigrasp::scene {

Eigen::Vector3d TriangleMesh::faceNormal(std::size_t t) const {
    const auto& tri = triangles[t];
    const Eigen::Vector3d e1 = vertices[tri[1]] - vertices[tri[0]];
    const Eigen::Vector3d e2 = vertices[tri[2]] - vertices[tri[0]];
    return e1.cross(e2).normalized();
}

namespace {

void appendNode(const aiScene& s, const aiNode& node, const aiMatrix4x4& parent, double scale,
                TriangleMesh& out) {
    const aiMatrix4x4 world = parent * node.mTransformation;
    for (unsigned m = 0; m < node.mNumMeshes; ++m) {
        const aiMesh& mesh = *s.mMeshes[node.mMeshes[m]];
        if (!(mesh.mPrimitiveTypes & aiPrimitiveType_TRIANGLE)) continue;
        const auto base = static_cast<std::uint32_t>(out.vertices.size());
        for (unsigned v = 0; v < mesh.mNumVertices; ++v) {
            const aiVector3D p = world * mesh.mVertices[v];
            out.vertices.emplace_back(p.x * scale, p.y * scale, p.z * scale);
        }
        for (unsigned f = 0; f < mesh.mNumFaces; ++f) {
            const aiFace& face = mesh.mFaces[f];
            if (face.mNumIndices != 3) continue;
            out.triangles.push_back(
                {base + face.mIndices[0], base + face.mIndices[1], base + face.mIndices[2]});
        }
    }
    for (unsigned c = 0; c < node.mNumChildren; ++c)
        appendNode(s, *node.mChildren[c], world, scale, out);
}

void computeVertexNormals(TriangleMesh& mesh) {
    mesh.vertexNormals.assign(mesh.vertices.size(), Eigen::Vector3d::Zero());
    for (const auto& tri : mesh.triangles) {
        const Eigen::Vector3d n = (mesh.vertices[tri[1]] - mesh.vertices[tri[0]])
                                      .cross(mesh.vertices[tri[2]] - mesh.vertices[tri[0]]);
        for (auto i : tri) mesh.vertexNormals[i] += n;  // area weighted
    }
    for (auto& n : mesh.vertexNormals) {
        const double len = n.norm();
        n = len > 0 ? Eigen::Vector3d(n / len) : Eigen::Vector3d::UnitZ();
    }
}

}  // namespace

MeshLoadResult loadMesh(const std::string& path, double scale) {
    Assimp::Importer importer;
    const aiScene* s = importer.ReadFile(
        path, aiProcess_Triangulate | aiProcess_JoinIdenticalVertices | aiProcess_SortByPType);
    if (!s || !s->mRootNode)
        throw MeshLoadError("cannot read mesh '" + path + "': " + importer.GetErrorString());
    auto mesh = std::make_shared<TriangleMesh>();
    appendNode(*s, *s->mRootNode, aiMatrix4x4(), scale, *mesh);
    if (mesh->triangles.empty())
        throw MeshLoadError("mesh '" + path + "' has no triangles");
    mesh->boundsMin = mesh->boundsMax = mesh->vertices.front();
    for (const auto& v : mesh->vertices) {
        mesh->boundsMin = mesh->boundsMin.cwiseMin(v);
        mesh->boundsMax = mesh->boundsMax.cwiseMax(v);
    }
    computeVertexNormals(*mesh);
    return {mesh, {}};
}

}  // namespace trigrasp::scene
