#include "scene/BulletMesh.h"

#include <BulletCollision/CollisionShapes/btBvhTriangleMeshShape.h>
#include <BulletCollision/CollisionShapes/btTriangleIndexVertexArray.h>

#include <stdexcept>

namespace trigrasp::scene {

BulletMesh::BulletMesh(MeshPtr mesh) : mesh_(std::move(mesh)) {
    if (!mesh_ || mesh_->triangles.empty())
        throw std::invalid_argument("BulletMesh: expected a mesh with triangles");
    vertices_.reserve(3 * mesh_->vertices.size());
    for (const auto& v : mesh_->vertices)
        for (int k = 0; k < 3; ++k) vertices_.push_back(static_cast<float>(v[k]));
    indices_.reserve(3 * mesh_->triangles.size());
    for (const auto& t : mesh_->triangles)
        for (auto i : t) indices_.push_back(static_cast<int>(i));
    array_ = std::make_unique<btTriangleIndexVertexArray>(
        static_cast<int>(mesh_->triangles.size()), indices_.data(),
        static_cast<int>(3 * sizeof(int)), static_cast<int>(mesh_->vertices.size()),
        vertices_.data(), static_cast<int>(3 * sizeof(float)));
    shape_ = std::make_unique<btBvhTriangleMeshShape>(array_.get(), true, true);
    shape_->setMargin(0.0f);  // triangles are exact; capsules carry their radius as margin
    tree_ = std::make_unique<MeshTree>(*mesh_);
}

BulletMesh::~BulletMesh() = default;

}  // namespace trigrasp::scene
