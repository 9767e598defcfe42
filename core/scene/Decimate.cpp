#include "scene/Decimate.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

namespace trigrasp::scene {
namespace {

struct Cluster {
    Eigen::Matrix3d a =
        Eigen::Matrix3d::Zero();  ///< sum of w n n^T over the planes of its triangles
    Eigen::Vector3d b = Eigen::Vector3d::Zero();  ///< sum of w n n^T p
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    int count = 0;
};

/// The vertex at the quadric error minimum, regularised toward the mean of
/// the cluster's vertices (a flat cluster has a whole plane of minima) and
/// kept inside the cell's box widened by half a cell.
Eigen::Vector3d representative(const Cluster& c, const Eigen::Vector3d& cellMin, double h) {
    const Eigen::Vector3d mean = c.sum / c.count;
    const double scale = c.a.trace();
    if (!(scale > 0)) return mean;
    const double eps = 1e-6 * scale;  // pulls a direction no plane fixes to the mean, biases the
                                      // others by eps / their weight
    const Eigen::Vector3d x =
        (c.a + eps * Eigen::Matrix3d::Identity()).ldlt().solve(c.b + eps * mean);
    const Eigen::Vector3d lo = cellMin - Eigen::Vector3d::Constant(0.5 * h),
                          hi = cellMin + Eigen::Vector3d::Constant(1.5 * h);
    if (!x.allFinite() || (x.array() < lo.array()).any() || (x.array() > hi.array()).any())
        return mean;
    return x;
}

/// One clustering at spacing H.
std::shared_ptr<TriangleMesh> cluster(const TriangleMesh& m, double h) {
    const std::size_t nv = m.vertices.size();
    const Eigen::Vector3d origin = m.boundsMin;
    // Cell keys, then cluster indices by sorting (no hash table to tune).
    std::vector<std::pair<std::uint64_t, std::uint32_t>> keyed(nv);
    for (std::size_t i = 0; i < nv; ++i) {
        const Eigen::Vector3d q = ((m.vertices[i] - origin) / h).array().floor();
        const auto k = [&](int d) { return std::uint64_t(std::clamp(q[d], 0.0, 2097151.0)); };
        keyed[i] = {(k(0) << 42) | (k(1) << 21) | k(2), std::uint32_t(i)};
    }
    std::sort(keyed.begin(), keyed.end());
    std::vector<std::uint32_t> clusterOf(nv);
    std::vector<Eigen::Vector3d> cellMin;
    std::uint32_t n = 0;
    for (std::size_t i = 0; i < nv; ++i) {
        if (i > 0 && keyed[i].first != keyed[i - 1].first) ++n;
        if (cellMin.size() <= n) {
            const std::uint64_t key = keyed[i].first;
            cellMin.push_back(origin + h * Eigen::Vector3d(double(key >> 42),
                                                           double((key >> 21) & 2097151u),
                                                           double(key & 2097151u)));
        }
        clusterOf[keyed[i].second] = n;
    }
    std::vector<Cluster> clusters(cellMin.size());
    for (std::size_t i = 0; i < nv; ++i) {
        clusters[clusterOf[i]].sum += m.vertices[i];
        ++clusters[clusterOf[i]].count;
    }
    for (const auto& t : m.triangles) {
        const Eigen::Vector3d cross =
            (m.vertices[t[1]] - m.vertices[t[0]]).cross(m.vertices[t[2]] - m.vertices[t[0]]);
        const double area2 = cross.norm();
        if (!(area2 > 0)) continue;
        const Eigen::Vector3d n = cross / area2;
        const Eigen::Matrix3d nn = area2 * n * n.transpose();
        const Eigen::Vector3d nnp = nn * m.vertices[t[0]];
        for (auto v : t) {
            clusters[clusterOf[v]].a += nn;
            clusters[clusterOf[v]].b += nnp;
        }
    }
    auto out = std::make_shared<TriangleMesh>();
    out->vertices.resize(clusters.size());
    for (std::size_t c = 0; c < clusters.size(); ++c)
        out->vertices[c] = representative(clusters[c], cellMin[c], h);
    // Triangles whose corners fall in three clusters, each once (rotated to
    // start at its smallest index, so the same triangle compares equal).
    out->triangles.reserve(m.triangles.size() / 4);
    for (const auto& t : m.triangles) {
        std::array<std::uint32_t, 3> c{clusterOf[t[0]], clusterOf[t[1]], clusterOf[t[2]]};
        if (c[0] == c[1] || c[1] == c[2] || c[0] == c[2]) continue;
        std::rotate(c.begin(), std::min_element(c.begin(), c.end()), c.end());
        out->triangles.push_back(c);
    }
    std::sort(out->triangles.begin(), out->triangles.end());
    out->triangles.erase(std::unique(out->triangles.begin(), out->triangles.end()),
                         out->triangles.end());
    out->boundsMin = m.boundsMin;
    out->boundsMax = m.boundsMax;
    out->watertight = m.watertight;
    return out;
}

double surfaceArea(const TriangleMesh& m) {
    double a = 0;
    for (const auto& t : m.triangles)
        a +=
            0.5 *
            (m.vertices[t[1]] - m.vertices[t[0]]).cross(m.vertices[t[2]] - m.vertices[t[0]]).norm();
    return a;
}

}  // namespace

Decimated decimate(const MeshPtr& mesh, std::size_t target) {
    if (!mesh || mesh->triangles.size() <= target || target < 4) return {mesh, 0.0};
    // A closed surface clustered at spacing h has about area / h^2 vertices
    // and twice as many triangles; refine h by the count it gave.
    double h = std::sqrt(2.0 * surfaceArea(*mesh) / double(target));
    std::shared_ptr<TriangleMesh> best;
    double bestH = h;
    for (int round = 0; round < 6 && h > 0; ++round) {
        auto next = cluster(*mesh, h);
        const double ratio = double(next->triangles.size()) / double(target);
        if (next->triangles.size() <= mesh->triangles.size() && ratio <= 1.25) {
            best = std::move(next);
            bestH = h;
            if (ratio >= 0.8) break;
            h /= std::sqrt(std::max(1.0 / ratio, 1.05)) * 0.98;  // too coarse: finer
        } else {
            h *= std::sqrt(std::max(ratio, 1.05)) * 1.02;  // too fine: coarser
        }
    }
    if (!best) return {mesh, 0.0};
    return {best, bestH};
}

}  // namespace trigrasp::scene
