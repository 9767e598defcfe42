#include "scene/MeshTree.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>

namespace trigrasp::scene {
namespace {

constexpr std::uint32_t kLeafSize = 4;

}  // namespace

/// Median split on the longest side of the centres' box: a balanced tree of
/// depth about log2(count / kLeafSize), far below kMaxDepth. Nodes are laid out
/// depth first: a left child follows its parent.
std::uint32_t MeshTree::build(const TriangleMesh& mesh, const std::vector<Eigen::Vector3d>& centre,
                              std::vector<std::uint32_t>& order, std::uint32_t begin,
                              std::uint32_t end, int depth) {
    const auto index = static_cast<std::uint32_t>(nodes_.size());
    nodes_.emplace_back();
    Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity()),
                    hi = -lo;
    Eigen::Vector3d clo = lo, chi = hi;
    for (std::uint32_t k = begin; k < end; ++k) {
        for (auto v : mesh.triangles[order[k]]) {
            lo = lo.cwiseMin(mesh.vertices[v]);
            hi = hi.cwiseMax(mesh.vertices[v]);
        }
        clo = clo.cwiseMin(centre[order[k]]);
        chi = chi.cwiseMax(centre[order[k]]);
    }
    nodes_[index].lo = lo;
    nodes_[index].hi = hi;
    if (end - begin <= kLeafSize || depth + 2 >= kMaxDepth) {
        nodes_[index].first = begin;
        nodes_[index].count = end - begin;
        return index;
    }
    int axis = 0;
    (chi - clo).maxCoeff(&axis);
    const std::uint32_t mid = begin + (end - begin) / 2;
    std::nth_element(
        order.begin() + begin, order.begin() + mid, order.begin() + end,
        [&](std::uint32_t x, std::uint32_t y) { return centre[x][axis] < centre[y][axis]; });
    build(mesh, centre, order, begin, mid, depth + 1);
    const std::uint32_t right = build(mesh, centre, order, mid, end, depth + 1);
    nodes_[index].first = right;
    nodes_[index].count = 0;
    return index;
}

MeshTree::MeshTree(const TriangleMesh& mesh) : mesh_(&mesh) {
    const std::size_t count = mesh.triangles.size();
    if (count == 0) throw std::invalid_argument("MeshTree: expected a mesh with triangles");
    std::vector<Eigen::Vector3d> centre(count);
    for (std::size_t t = 0; t < count; ++t) {
        const auto& tri = mesh.triangles[t];
        centre[t] = (mesh.vertices[tri[0]] + mesh.vertices[tri[1]] + mesh.vertices[tri[2]]) / 3.0;
    }
    std::vector<std::uint32_t> order(count);
    std::iota(order.begin(), order.end(), 0u);
    nodes_.reserve(2 * count);
    build(mesh, centre, order, 0, static_cast<std::uint32_t>(count), 0);

    tris_.resize(count);
    std::vector<std::uint8_t> used(mesh.vertices.size(), 0);
    for (std::size_t k = 0; k < count; ++k) {
        const auto t = order[k];
        const auto& tri = mesh.triangles[t];
        tris_[k] = {mesh.vertices[tri[0]], mesh.vertices[tri[1]], mesh.vertices[tri[2]], tri, t};
        for (auto v : tri) used[v] = 1;
    }
    for (std::uint32_t v = 0; v < used.size(); ++v)
        if (!used[v]) looseVertices_.push_back(v);
}

bool MeshTree::lowestBelow(const Eigen::RowVector3d& dir, double cutoff, double& value,
                           std::uint32_t& vertex) const {
    const auto& verts = mesh_->vertices;
    double best = cutoff;
    std::uint32_t at = std::numeric_limits<std::uint32_t>::max();
    auto consider = [&](std::uint32_t v) {
        const double z = dir.dot(verts[v]);  // the same expression a linear scan evaluates
        if (z < best || (z == best && at != std::numeric_limits<std::uint32_t>::max() && v < at))
            best = z, at = v;
    };
    for (auto v : looseVertices_) consider(v);
    const Eigen::Array3d absDir = dir.transpose().cwiseAbs().array();
    // A box's lowest value, less a rounding allowance so the pruning never
    // drops a vertex whose own dot product rounds lower.
    auto bound = [&](const Node& n) {
        const Eigen::Vector3d c = 0.5 * (n.lo + n.hi), h = 0.5 * (n.hi - n.lo);
        const double exact = dir.dot(c) - (absDir * h.array()).sum();
        return exact - 1e-12 * ((absDir * (c.array().abs() + h.array())).sum() + 1e-300);
    };
    std::uint32_t stack[kMaxDepth];
    int top = 0;
    stack[top++] = 0;
    while (top > 0) {
        const Node& n = nodes_[stack[--top]];
        if (bound(n) > best) continue;
        if (n.count) {
            for (std::uint32_t k = n.first; k < n.first + n.count; ++k)
                for (auto v : tris_[k].vertices) consider(v);
            continue;
        }
        const auto self = static_cast<std::uint32_t>(&n - nodes_.data());
        const Node &l = nodes_[self + 1], &r = nodes_[n.first];
        // Visit the lower child first (pushed last): the bound tightens sooner.
        if (bound(l) <= bound(r)) {
            stack[top++] = n.first;
            stack[top++] = self + 1;
        } else {
            stack[top++] = self + 1;
            stack[top++] = n.first;
        }
    }
    if (at == std::numeric_limits<std::uint32_t>::max()) return false;
    value = best;
    vertex = at;
    return true;
}

int MeshTree::crossings(const Eigen::Vector3d& o, const Eigen::Vector3d& d) const {
    const Eigen::Array3d inv = d.cwiseInverse().array();
    int hits = 0;
    std::uint32_t stack[kMaxDepth];
    int top = 0;
    stack[top++] = 0;
    while (top > 0) {
        const Node& n = nodes_[stack[--top]];
        const Eigen::Array3d t0 = (n.lo - o).array() * inv, t1 = (n.hi - o).array() * inv;
        const double enter = t0.min(t1).maxCoeff(), leave = t0.max(t1).minCoeff();
        if (leave < std::max(enter, 0.0)) continue;
        if (n.count) {
            for (std::uint32_t k = n.first; k < n.first + n.count; ++k)
                if (geom::rayTriangle(o, d, tris_[k].a, tris_[k].b, tris_[k].c) > 0) ++hits;
            continue;
        }
        const auto self = static_cast<std::uint32_t>(&n - nodes_.data());
        stack[top++] = n.first;
        stack[top++] = self + 1;
    }
    return hits;
}

bool MeshTree::contains(const Eigen::Vector3d& point) const {
    if ((point.array() < lo().array()).any() || (point.array() > hi().array()).any()) return false;
    static const Eigen::Vector3d dirs[3] = {Eigen::Vector3d(0.5773, 0.6412, 0.5064).normalized(),
                                            Eigen::Vector3d(-0.7123, 0.2987, -0.6352).normalized(),
                                            Eigen::Vector3d(0.1877, -0.8461, 0.4990).normalized()};
    int inside = 0;
    for (const auto& d : dirs) inside += crossings(point, d) % 2;
    return inside >= 2;
}

double MeshTree::nearestToSegment(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1,
                                  Eigen::Vector3d& onSegment, Eigen::Vector3d& onTriangle) const {
    const Eigen::Vector3d d = p1 - p0;
    double best2 = std::numeric_limits<double>::infinity();
    std::uint32_t stack[kMaxDepth];
    int top = 0;
    stack[top++] = 0;
    while (top > 0) {
        const Node& n = nodes_[stack[--top]];
        if (geom::segmentBoxDistanceSquared(p0, d, n.lo, n.hi) >= best2) continue;
        if (n.count) {
            for (std::uint32_t k = n.first; k < n.first + n.count; ++k) {
                const auto st = geom::segmentTriangle(p0, p1, tris_[k].a, tris_[k].b, tris_[k].c);
                if (st.distance * st.distance < best2) {
                    best2 = st.distance * st.distance;
                    onSegment = st.onSegment;
                    onTriangle = st.onTriangle;
                }
            }
            continue;
        }
        const auto self = static_cast<std::uint32_t>(&n - nodes_.data());
        stack[top++] = n.first;
        stack[top++] = self + 1;
    }
    return std::sqrt(best2);
}

}  // namespace trigrasp::scene
