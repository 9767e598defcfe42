// The object's triangle mesh as a Bullet BVH shape (single precision, object
// frame), built once per mesh and shared by the picker and the collision world,
// with the double-precision box tree the collision world's exact queries use.
#pragma once

#include <memory>
#include <vector>

#include "scene/Mesh.h"
#include "scene/MeshTree.h"

class btBvhTriangleMeshShape;
class btTriangleIndexVertexArray;

namespace trigrasp::scene {

class BulletMesh {
public:
    explicit BulletMesh(MeshPtr mesh);  ///< throws std::invalid_argument on an empty mesh
    ~BulletMesh();
    BulletMesh(const BulletMesh&) = delete;
    BulletMesh& operator=(const BulletMesh&) = delete;

    const TriangleMesh& mesh() const { return *mesh_; }
    const MeshPtr& meshPtr() const { return mesh_; }
    btBvhTriangleMeshShape* shape() const { return shape_.get(); }
    const MeshTree& tree() const { return *tree_; }

private:
    MeshPtr mesh_;
    std::vector<float> vertices_;
    std::vector<int> indices_;
    std::unique_ptr<btTriangleIndexVertexArray> array_;
    std::unique_ptr<btBvhTriangleMeshShape> shape_;
    std::unique_ptr<MeshTree> tree_;
};

using BulletMeshPtr = std::shared_ptr<const BulletMesh>;

}  // namespace trigrasp::scene
