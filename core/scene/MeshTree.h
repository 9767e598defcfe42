// A bounding-box tree over the object's triangles in double precision, built
// once per mesh (BulletMesh owns it): the collision world's exact queries run
// on it with a fixed-size stack and allocate nothing.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <vector>

#include "scene/Distance.h"
#include "scene/Mesh.h"

namespace trigrasp::scene {

class MeshTree {
public:
    struct Node {
        Eigen::Vector3d lo, hi;
        std::uint32_t first =
            0;  ///< leaf: first triangle in tris(); inner: index of the right child
        std::uint32_t count =
            0;  ///< leaf: number of triangles; inner: 0 (the left child follows the node)
    };
    struct Tri {
        Eigen::Vector3d a, b, c;                ///< corners, as in the mesh
        std::array<std::uint32_t, 3> vertices;  ///< their indices in the mesh
        std::uint32_t index = 0;                ///< the triangle's index in the mesh
    };

    /// MESH must outlive the tree (BulletMesh keeps both).
    explicit MeshTree(const TriangleMesh& mesh);

    const std::vector<Node>& nodes() const { return nodes_; }
    const std::vector<Tri>& tris() const { return tris_; }
    const Eigen::Vector3d& lo() const { return nodes_.front().lo; }
    const Eigen::Vector3d& hi() const { return nodes_.front().hi; }

    /// The vertex with the smallest DIR . v among those below CUTOFF (ties: the
    /// lowest index, as a linear scan would pick). False when none is below.
    bool lowestBelow(const Eigen::RowVector3d& dir, double cutoff, double& value,
                     std::uint32_t& vertex) const;

    /// Calls F(const Tri&) for every triangle whose box is within RADIUS of segment P0P1.
    template <class F>
    void forEachNearSegment(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1, double radius,
                            F&& f) const;

    /// Ray parity: is POINT inside the closed surface? (Three rays in fixed
    /// general directions, majority vote, so a ray grazing an edge cannot flip it.)
    bool contains(const Eigen::Vector3d& point) const;

    /// Distance from segment P0P1 to the nearest triangle, with the closest points.
    double nearestToSegment(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1,
                            Eigen::Vector3d& onSegment, Eigen::Vector3d& onTriangle) const;

    static constexpr int kMaxDepth = 64;

private:
    std::uint32_t build(const TriangleMesh& mesh, const std::vector<Eigen::Vector3d>& centre,
                        std::vector<std::uint32_t>& order, std::uint32_t begin, std::uint32_t end,
                        int depth);
    int crossings(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction) const;

    const TriangleMesh* mesh_;
    std::vector<Node> nodes_;
    std::vector<Tri> tris_;
    std::vector<std::uint32_t> looseVertices_;  ///< vertices no triangle uses
};

template <class F>
void MeshTree::forEachNearSegment(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1,
                                  double radius, F&& f) const {
    const Eigen::Vector3d d = p1 - p0;
    const Eigen::Vector3d segLo = p0.cwiseMin(p1).array() - radius,
                          segHi = p0.cwiseMax(p1).array() + radius;
    const double r2 = radius * radius;
    std::uint32_t stack[kMaxDepth];
    int top = 0;
    stack[top++] = 0;
    while (top > 0) {
        const Node& n = nodes_[stack[--top]];
        if ((n.lo.array() > segHi.array()).any() || (n.hi.array() < segLo.array()).any()) continue;
        if (geom::segmentBoxDistanceSquared(p0, d, n.lo, n.hi) > r2) continue;
        if (n.count) {
            for (std::uint32_t k = n.first; k < n.first + n.count; ++k) f(tris_[k]);
            continue;
        }
        const auto self = static_cast<std::uint32_t>(&n - nodes_.data());
        stack[top++] = n.first;
        stack[top++] = self + 1;
    }
}

}  // namespace trigrasp::scene
