#include "quality/DirectionBound.h"

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>

namespace trigrasp::quality {

DirectionSet::DirectionSet(int words) : dirs_(static_cast<std::size_t>(6 * 64 * words)) {
    std::mt19937_64 rng(0x7269677261737021ULL);
    const auto unit = [&] { return (static_cast<double>(rng() >> 11) + 0.5) * 0x1.0p-53; };
    const int n = 64 * words;
    for (int d = 0; d < n; ++d) {
        Eigen::Map<Eigen::Matrix<double, 6, 1>> u(dirs_.data() + 6 * d);
        if (d < 12) {
            u.setZero();
            u[d / 2] = d % 2 ? -1.0 : 1.0;
            continue;
        }
        // Gaussian components (Box-Muller): a direction uniform on the sphere.
        for (int k = 0; k < 6; k += 2) {
            const double r = std::sqrt(-2.0 * std::log(unit())),
                         a = 2.0 * std::numbers::pi * unit();
            u[k] = r * std::cos(a);
            u[k + 1] = r * std::sin(a);
        }
        u.normalize();
    }
}

void DirectionSet::support(const double* wrenches, int count, double* out) const {
    const int n = size();
    using Row = Eigen::Matrix<double, 1, 6>;
    for (int d = 0; d < n; ++d) {
        const Eigen::Map<const Row> u(dirs_.data() + 6 * d);
        double h = -std::numeric_limits<double>::infinity();
        for (int i = 0; i < count; ++i)
            h = std::max(h, u.dot(Eigen::Map<const Row>(wrenches + 6 * i)));
        out[d] = h;
    }
}

bool pairAxis(const Vec3& p, const Vec3& q, const Vec3& c, double length, Wrench6& u) {
    const Vec3 d = q - p;
    const double norm = d.norm();
    if (!(norm > 0.0)) return false;
    // The moment of f at x about the axis (p, e) is e . ((x - p) x f), zero
    // for x on the axis; as a wrench component it is f . ((p - c) x e) plus
    // (L e) . ((x - c) x f / L).
    const Vec3 e = d / norm;
    u.head<3>() = (p - c).cross(e);
    u.tail<3>() = length * e;
    u.normalize();
    return true;
}

}  // namespace trigrasp::quality
