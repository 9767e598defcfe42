#include "quality/MinkowskiEpsilon.h"

#include <Eigen/QR>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace trigrasp::quality {

namespace {

using Mat64 = Eigen::Matrix<double, 6, 4>;

struct Support {
    const ConePolygons& p;
    std::array<double, kMaxEdges> cosines{}, sines{};

    explicit Support(const ConePolygons& polygons) : p(polygons) {
        for (int j = 0; j < p.m; ++j) {
            const double a = 2.0 * std::numbers::pi * j / p.m;
            cosines[j] = std::cos(a);
            sines[j] = std::sin(a);
        }
    }

    // h(u) of the sum: the sum of each polygon's largest u . vertex.
    double operator()(const Wrench6& u) const {
        double h = 0.0;
        for (int i = 0; i < 3; ++i) {
            const double beta = u.dot(p.b[i]), gamma = u.dot(p.c[i]);
            double best = -std::numeric_limits<double>::infinity();
            for (int j = 0; j < p.m; ++j)
                best = std::max(best, cosines[j] * beta + sines[j] * gamma);
            h += u.dot(p.a[i]) + best;
        }
        return h;
    }

    // The smaller of h(u) and h(-u) for a unit U.
    double both(const Wrench6& u) const { return std::min((*this)(u), (*this)(-u)); }
};

}  // namespace

std::optional<double> minkowskiInsideDistance(const ConePolygons& p) {
    const Support h(p);
    double scale = 0.0;
    for (int i = 0; i < 3; ++i) scale = std::max({scale, p.b[i].norm(), p.c[i].norm()});
    double least = std::numeric_limits<double>::infinity();
    for (int c = 0; c < 3; ++c) {
        const int a = (c + 1) % 3, b = (c + 2) % 3;
        Mat64 planes;
        planes << p.b[a], p.c[a], p.b[b], p.c[b];
        const Eigen::HouseholderQR<Mat64> qr(planes);
        const auto& r = qr.matrixQR();
        for (int k = 0; k < 4; ++k)
            if (std::abs(r(k, k)) <= 1e-9 * scale) return std::nullopt;
        const Eigen::Matrix<double, 6, 6> q = qr.householderQ();
        const Wrench6 q1 = q.col(4), q2 = q.col(5);
        // Two whole planes and edge j of the third.
        for (int j = 0; j < p.m; ++j) {
            const double a0 = 2.0 * std::numbers::pi * j / p.m,
                         a1 = 2.0 * std::numbers::pi * (j + 1) / p.m;
            const Wrench6 e =
                (std::cos(a1) - std::cos(a0)) * p.b[c] + (std::sin(a1) - std::sin(a0)) * p.c[c];
            Wrench6 u = e.dot(q2) * q1 - e.dot(q1) * q2;
            if (u.norm() <= 1e-12 * e.norm()) continue;  // the edge lies in the two planes
            least = std::min(least, h.both(u.normalized()));
        }
        if (c > 0) continue;
        // All three planes, when they span five dimensions only.
        Eigen::Matrix2d m;
        m << p.b[c].dot(q1), p.b[c].dot(q2), p.c[c].dot(q1), p.c[c].dot(q2);
        if (std::abs(m.determinant()) > 1e-12 * scale * scale) continue;
        const Eigen::Vector2d row = m.row(0).norm() >= m.row(1).norm() ? Eigen::Vector2d(m.row(0))
                                                                       : Eigen::Vector2d(m.row(1));
        if (row.norm() == 0.0) {
            least = std::min({least, h.both(q1), h.both(q2)});
            continue;
        }
        least = std::min(least, h.both((-row.y() * q1 + row.x() * q2).normalized()));
    }
    return least;
}

}  // namespace trigrasp::quality
