#include "viewport/MeshClusters.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <utility>

namespace trigrasp::widgets {
namespace {

// Normal directions are binned on the faces of a cube, kGrid x kGrid cells a
// face: a bin's normals stay within about 20 degrees of each other.
constexpr int kGrid = 4;
constexpr int kDegenerateBin = 6 * kGrid * kGrid;

struct Triangle {
    Eigen::Vector3d centroid;
    Eigen::Vector3d normal;  ///< unit, or zero for a degenerate triangle
    std::uint32_t index;     ///< triangle number in the input
    int bin;
};

int normalBin(const Eigen::Vector3d& n) {
    if (n.isZero()) return kDegenerateBin;
    int major = 0;
    n.cwiseAbs().maxCoeff(&major);
    const double m = std::abs(n[major]);
    const double u = n[(major + 1) % 3] / m, v = n[(major + 2) % 3] / m;
    const auto cell = [](double t) {
        return std::clamp(int((t + 1.0) * 0.5 * kGrid), 0, kGrid - 1);
    };
    const int face = 2 * major + (n[major] < 0 ? 1 : 0);
    return (face * kGrid + cell(u)) * kGrid + cell(v);
}

MeshCluster boundCluster(const std::vector<Triangle>& tris, std::size_t begin, std::size_t end,
                         const std::vector<Eigen::Vector3f>& positions,
                         const std::vector<std::uint32_t>& indices) {
    MeshCluster c;
    Eigen::AlignedBox3d box;
    Eigen::Vector3d normalSum = Eigen::Vector3d::Zero();
    bool anyFace = false;
    for (std::size_t i = begin; i < end; ++i) {
        for (int k = 0; k < 3; ++k)
            box.extend(positions[indices[3 * tris[i].index + k]].cast<double>());
        normalSum += tris[i].normal;
        anyFace |= !tris[i].normal.isZero();
    }
    const Eigen::Vector3d centre = box.center();
    double r2 = 0.0;
    for (std::size_t i = begin; i < end; ++i)
        for (int k = 0; k < 3; ++k)
            r2 = std::max(
                r2,
                (positions[indices[3 * tris[i].index + k]].cast<double>() - centre).squaredNorm());
    c.centre = centre.cast<float>();
    // Rounding to float must not shrink the sphere below the vertices.
    c.radius = float(std::sqrt(r2) * (1.0 + 1e-5) + 1e-6 * (centre.norm() + 1.0));
    const double sumNorm = normalSum.norm();
    if (!anyFace || !(sumNorm > 0.0)) return c;  // only degenerate triangles: never culled
    const Eigen::Vector3d axis = normalSum / sumNorm;
    double cosMin = 1.0;
    for (std::size_t i = begin; i < end; ++i)
        if (!tris[i].normal.isZero()) cosMin = std::min(cosMin, tris[i].normal.dot(axis));
    // A margin of 1e-3 (about 0.06 degrees at the cone's edge) covers the
    // float rounding of the positions the rasteriser decides facing on.
    cosMin -= 1e-3;
    c.axis = axis.cast<float>();
    if (cosMin <= 0.0) return c;  // normals spread over 90 degrees: some face any eye
    c.cosHalfAngle = float(cosMin);
    c.sinHalfAngle = float(std::sqrt(1.0 - cosMin * cosMin));
    c.cullable = true;
    return c;
}

}  // namespace

ClusteredMesh clusterTriangles(const std::vector<Eigen::Vector3f>& positions,
                               const std::vector<std::uint32_t>& indices, int maxTriangles) {
    const std::size_t count = indices.size() / 3;
    const std::size_t limit = std::size_t(std::max(maxTriangles, 1));
    std::vector<Triangle> tris(count);
    for (std::size_t t = 0; t < count; ++t) {
        const Eigen::Vector3d a = positions[indices[3 * t]].cast<double>();
        const Eigen::Vector3d b = positions[indices[3 * t + 1]].cast<double>();
        const Eigen::Vector3d c = positions[indices[3 * t + 2]].cast<double>();
        const Eigen::Vector3d n = (b - a).cross(c - a);
        const double len = n.norm();
        tris[t] = {(a + b + c) / 3.0,
                   len > 0.0 ? Eigen::Vector3d(n / len) : Eigen::Vector3d::Zero(), std::uint32_t(t),
                   0};
        tris[t].bin = normalBin(tris[t].normal);
    }
    std::stable_sort(tris.begin(), tris.end(),
                     [](const Triangle& x, const Triangle& y) { return x.bin < y.bin; });

    ClusteredMesh out;
    out.indices.reserve(indices.size());
    // Each bin is split at the median centroid along its longest extent
    // until the pieces are small enough; pieces are emitted depth first, so
    // neighbours in the index list are neighbours on the surface.
    std::vector<std::pair<std::size_t, std::size_t>> stack;
    for (std::size_t binBegin = 0; binBegin < count;) {
        std::size_t binEnd = binBegin;
        while (binEnd < count && tris[binEnd].bin == tris[binBegin].bin) ++binEnd;
        stack.emplace_back(binBegin, binEnd);
        while (!stack.empty()) {
            const auto [begin, end] = stack.back();
            stack.pop_back();
            if (end - begin > limit) {
                Eigen::AlignedBox3d box;
                for (std::size_t i = begin; i < end; ++i) box.extend(tris[i].centroid);
                int axis = 0;
                box.sizes().maxCoeff(&axis);
                const std::size_t mid = begin + (end - begin) / 2;
                std::nth_element(tris.begin() + std::ptrdiff_t(begin),
                                 tris.begin() + std::ptrdiff_t(mid),
                                 tris.begin() + std::ptrdiff_t(end),
                                 [axis](const Triangle& x, const Triangle& y) {
                                     return x.centroid[axis] < y.centroid[axis];
                                 });
                stack.emplace_back(mid, end);
                stack.emplace_back(begin, mid);
                continue;
            }
            MeshCluster c = boundCluster(tris, begin, end, positions, indices);
            c.firstIndex = std::uint32_t(out.indices.size());
            c.indexCount = std::uint32_t(3 * (end - begin));
            for (std::size_t i = begin; i < end; ++i)
                for (int k = 0; k < 3; ++k) out.indices.push_back(indices[3 * tris[i].index + k]);
            out.clusters.push_back(c);
        }
        binBegin = binEnd;
    }
    return out;
}

bool clusterFacesAway(const MeshCluster& c, const Eigen::Vector3f& eyeObject) {
    if (!c.cullable) return false;
    // A triangle with unit normal n through a point p of the sphere faces
    // away when n·(eye - p) < 0. Over the sphere, n·(eye - p) <= n·d + r with
    // d = eye - centre; over the cone, n·d <= |d| cos(beta - alpha) where
    // beta is the angle between d and the axis. So the cluster faces away
    // when |d| (cos beta cos alpha + sin beta sin alpha) + r < 0.
    const Eigen::Vector3f d = eyeObject - c.centre;
    const float along = d.dot(c.axis);
    const float across = std::sqrt(std::max(d.squaredNorm() - along * along, 0.0f));
    return along * c.cosHalfAngle + across * c.sinHalfAngle + c.radius < 0.0f;
}

}  // namespace trigrasp::widgets
