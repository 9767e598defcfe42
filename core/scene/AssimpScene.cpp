#include "scene/AssimpScene.h"

#include <assimp/scene.h>

#include <utility>

namespace trigrasp::scene {
namespace {

/// Welds while it appends: the positions go straight into OUT once each, and
/// INDEX (reused between meshes) maps the mesh's vertices to them.
void appendMesh(const aiMesh& mesh, const aiMatrix4x4& world, RawMesh& out, PositionWelder& welder,
                std::vector<std::uint32_t>& index, CollectCounts& counts) {
    const bool mirrored = world.Determinant() < 0;
    if (mesh.mVertices == nullptr) {
        counts.badIndices += mesh.mNumFaces;
        return;
    }
    index.resize(mesh.mNumVertices);
    if (world.IsIdentity()) {
        for (unsigned v = 0; v < mesh.mNumVertices; ++v) {
            const aiVector3D& p = mesh.mVertices[v];
            index[v] = welder.add(Eigen::Vector3d(p.x, p.y, p.z));
        }
    } else {
        for (unsigned v = 0; v < mesh.mNumVertices; ++v) {
            const aiVector3D p = world * mesh.mVertices[v];
            index[v] = welder.add(Eigen::Vector3d(p.x, p.y, p.z));
        }
    }
    for (unsigned f = 0; f < mesh.mNumFaces; ++f) {
        const aiFace& face = mesh.mFaces[f];
        if (face.mNumIndices != 3 || face.mIndices == nullptr) {
            ++counts.otherPrimitives;
            continue;
        }
        std::array<std::uint32_t, 3> t{face.mIndices[0], face.mIndices[1], face.mIndices[2]};
        if (t[0] >= mesh.mNumVertices || t[1] >= mesh.mNumVertices || t[2] >= mesh.mNumVertices) {
            ++counts.badIndices;
            continue;
        }
        if (mirrored) std::swap(t[1], t[2]);
        out.triangles.push_back({index[t[0]], index[t[1]], index[t[2]]});
    }
}

}  // namespace

void collectTriangles(const aiScene& scene, RawMesh& out, CollectCounts& counts) {
    std::size_t vertices = 0, faces = 0;
    for (unsigned m = 0; m < scene.mNumMeshes; ++m) {
        if (scene.mMeshes[m] == nullptr) continue;
        vertices += scene.mMeshes[m]->mNumVertices;
        faces += scene.mMeshes[m]->mNumFaces;
    }
    // Files that repeat corners (STL) weld to about a sixth: reserve for that,
    // the vector grows if needed.
    out.positions.reserve(out.positions.size() + vertices / 4 + 16);
    out.triangles.reserve(out.triangles.size() + faces);
    out.welded = out.welded || out.positions.empty();
    PositionWelder welder(out.positions, vertices);
    std::vector<std::uint32_t> remap;
    std::vector<std::pair<const aiNode*, aiMatrix4x4>> stack{{scene.mRootNode, aiMatrix4x4()}};
    while (!stack.empty()) {
        const auto [node, parent] = stack.back();
        stack.pop_back();
        if (node == nullptr) continue;
        const aiMatrix4x4 world = parent * node->mTransformation;
        for (unsigned m = 0; m < node->mNumMeshes; ++m) {
            const unsigned index = node->mMeshes[m];
            if (index < scene.mNumMeshes && scene.mMeshes[index] != nullptr)
                appendMesh(*scene.mMeshes[index], world, out, welder, remap, counts);
        }
        for (unsigned c = 0; c < node->mNumChildren; ++c)
            stack.emplace_back(node->mChildren[c], world);
    }
}

}  // namespace trigrasp::scene
