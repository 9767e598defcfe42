#include "quality/UnionEpsilon.h"

#include <Eigen/QR>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace trigrasp::quality {

namespace {

struct Polygons {
    const ConePolygons& p;
    std::array<double, kMaxEdges> cosines{}, sines{};
    std::array<std::array<Wrench6, kMaxEdges>, 3> vertex;
    double scale = 0.0;

    explicit Polygons(const ConePolygons& polygons) : p(polygons) {
        for (int j = 0; j < p.m; ++j) {
            const double a = 2.0 * std::numbers::pi * j / p.m;
            cosines[j] = std::cos(a);
            sines[j] = std::sin(a);
        }
        for (int i = 0; i < 3; ++i) {
            for (int j = 0; j < p.m; ++j)
                vertex[i][j] = p.a[i] + cosines[j] * p.b[i] + sines[j] * p.c[i];
            scale = std::max({scale, p.a[i].norm(), p.b[i].norm(), p.c[i].norm()});
        }
    }

    Wrench6 edge(int i, int j) const { return vertex[i][(j + 1) % p.m] - vertex[i][j]; }

    // The smaller of the hull's supports along U and -U.
    double both(const Wrench6& u) const {
        double up = -std::numeric_limits<double>::infinity(), down = up;
        for (int i = 0; i < 3; ++i) {
            const double s = u.dot(p.a[i]), beta = u.dot(p.b[i]), gamma = u.dot(p.c[i]);
            double hi = -std::numeric_limits<double>::infinity(), lo = -hi;
            for (int j = 0; j < p.m; ++j) {
                const double v = cosines[j] * beta + sines[j] * gamma;
                hi = std::max(hi, v);
                lo = std::min(lo, v);
            }
            up = std::max(up, s + hi);
            down = std::max(down, -s - lo);
        }
        return std::min(up, down);
    }
};

// An orthonormal basis of the complement of the columns of V (6 x K), or
// false when they are dependent.
template <int K>
bool complement(const Eigen::Matrix<double, 6, K>& v, double scale,
                Eigen::Matrix<double, 6, 6 - K>& out) {
    const Eigen::HouseholderQR<Eigen::Matrix<double, 6, K>> qr(v);
    for (int k = 0; k < K; ++k)
        if (std::abs(qr.matrixQR()(k, k)) <= 1e-9 * scale) return false;
    const Eigen::Matrix<double, 6, 6> q = qr.householderQ();
    out = q.template rightCols<6 - K>();
    return true;
}

// The unit vector of the 2-D span Q orthogonal to W; false when W is
// (nearly) orthogonal to the whole span.
bool lastNormal(const Eigen::Matrix<double, 6, 2>& q, const Wrench6& w, double scale, Wrench6& u) {
    const double x = w.dot(q.col(0)), y = w.dot(q.col(1));
    if (std::hypot(x, y) <= 1e-9 * scale) return false;
    u = (y * q.col(0) - x * q.col(1)).normalized();
    return true;
}

}  // namespace

std::optional<double> unionInsideDistance(const ConePolygons& cp) {
    const Polygons p(cp);
    const int m = cp.m;
    const double s = p.scale;
    double least = std::numeric_limits<double>::infinity();
    Eigen::Matrix<double, 6, 2> q2;
    Wrench6 u;
    // Two whole polygons.
    for (int a = 0; a < 3; ++a) {
        const int b = (a + 1) % 3;
        Eigen::Matrix<double, 6, 4> v;
        v << cp.b[a], cp.c[a], cp.b[b], cp.c[b];
        if (!complement<4>(v, s, q2) || !lastNormal(q2, cp.a[b] - cp.a[a], s, u))
            return std::nullopt;
        least = std::min(least, p.both(u));
    }
    // A whole polygon A, edge J of B and corner K of C.
    for (int a = 0; a < 3; ++a)
        for (int b = 0; b < 3; ++b) {
            if (b == a) continue;
            const int c = 3 - a - b;
            for (int j = 0; j < m; ++j) {
                Eigen::Matrix<double, 6, 4> v;
                v << cp.b[a], cp.c[a], p.edge(b, j), p.vertex[b][j] - cp.a[a];
                if (!complement<4>(v, s, q2)) return std::nullopt;
                for (int k = 0; k < m; ++k) {
                    if (!lastNormal(q2, p.vertex[c][k] - cp.a[a], s, u)) return std::nullopt;
                    least = std::min(least, p.both(u));
                }
            }
        }
    // Edges J, K, L of the three polygons.
    Eigen::Matrix<double, 6, 3> q3;
    for (int j = 0; j < m; ++j)
        for (int k = 0; k < m; ++k) {
            Eigen::Matrix<double, 6, 3> v;
            v << p.edge(0, j), p.edge(1, k), p.vertex[1][k] - p.vertex[0][j];
            if (!complement<3>(v, s, q3)) return std::nullopt;
            for (int l = 0; l < m; ++l) {
                const Eigen::Vector3d e = q3.transpose() * p.edge(2, l);
                const Eigen::Vector3d d = q3.transpose() * (p.vertex[2][l] - p.vertex[0][j]);
                const Eigen::Vector3d n = e.cross(d);
                if (n.norm() <= 1e-9 * s * s) return std::nullopt;
                least = std::min(least, p.both((q3 * n).normalized()));
            }
        }
    return least;
}

}  // namespace trigrasp::quality
