#include "scene/SmoothNormals.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace trigrasp::scene {

bool validCreaseAngle(double deg) { return std::isfinite(deg) && deg >= 0.0 && deg <= 180.0; }

SmoothNormals::SmoothNormals(MeshPtr mesh) : mesh_(std::move(mesh)) {
    if (!mesh_) throw std::invalid_argument("SmoothNormals: expected a mesh, got none");
    const auto& m = *mesh_;
    const std::size_t nt = m.triangles.size(), nv = m.vertices.size();
    faceNormals_.resize(nt);
    cornerAngles_.resize(3 * nt);
    start_.assign(nv + 1, 0);
    for (std::size_t t = 0; t < nt; ++t) {
        const auto& tri = m.triangles[t];
        const Eigen::Vector3d n = (m.vertices[tri[1]] - m.vertices[tri[0]])
                                      .cross(m.vertices[tri[2]] - m.vertices[tri[0]]);
        faceNormals_[t] = n.norm() > 0 ? Eigen::Vector3d(n.normalized()) : Eigen::Vector3d::UnitZ();
        for (int c = 0; c < 3; ++c) {
            const Eigen::Vector3d a = m.vertices[tri[(c + 1) % 3]] - m.vertices[tri[c]];
            const Eigen::Vector3d b = m.vertices[tri[(c + 2) % 3]] - m.vertices[tri[c]];
            cornerAngles_[3 * t + c] = std::atan2(a.cross(b).norm(), a.dot(b));
            ++start_[tri[c] + 1];
        }
    }
    for (std::size_t v = 0; v < nv; ++v) start_[v + 1] += start_[v];
    incident_.resize(3 * nt);
    std::vector<std::uint32_t> fill(start_.begin(), start_.end() - 1);
    for (std::size_t t = 0; t < nt; ++t)
        for (int c = 0; c < 3; ++c)
            incident_[fill[m.triangles[t][c]]++] = static_cast<std::uint32_t>(3 * t + c);
}

Eigen::Vector3d SmoothNormals::cornerSum(std::uint32_t t, int c, double creaseCos,
                                         bool& flat) const {
    const Eigen::Vector3d& own = faceNormals_[t];
    const std::uint32_t v = mesh_->triangles[t][c];
    const double coplanarCos = std::cos(kCoplanarRad);
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    flat = true;
    for (std::uint32_t k = start_[v]; k < start_[v + 1]; ++k) {
        const std::uint32_t f = incident_[k] / 3;
        const double d = faceNormals_[f].dot(own);
        if (f != t && d < creaseCos) continue;  // across a crease
        if (d < coplanarCos) flat = false;
        sum += cornerAngles_[incident_[k]] * faceNormals_[f];
    }
    return sum;
}

Eigen::Vector3d SmoothNormals::corner(std::uint32_t t, int c, double creaseDeg) const {
    bool flat = true;
    const Eigen::Vector3d s = cornerSum(t, c, std::cos(creaseDeg * std::numbers::pi / 180.0), flat);
    if (flat || !(s.norm() > 0)) return faceNormals_[t];
    return s.normalized();
}

Eigen::Vector3d SmoothNormals::at(std::uint32_t t, double u, double v, double creaseDeg) const {
    const double creaseCos = std::cos(creaseDeg * std::numbers::pi / 180.0);
    const double weight[3] = {1.0 - u - v, u, v};
    Eigen::Vector3d s = Eigen::Vector3d::Zero();
    bool allFlat = true;
    for (int c = 0; c < 3; ++c) {
        bool flat = true;
        const Eigen::Vector3d n = cornerSum(t, c, creaseCos, flat);
        allFlat = allFlat && flat;
        s += weight[c] *
             (flat || !(n.norm() > 0) ? faceNormals_[t] : Eigen::Vector3d(n.normalized()));
    }
    if (allFlat || !(s.norm() > 1e-9)) return faceNormals_[t];
    return s.normalized();
}

}  // namespace trigrasp::scene
