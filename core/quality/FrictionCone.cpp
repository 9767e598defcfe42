#include "quality/FrictionCone.h"

#include <cmath>
#include <numbers>
#include <string>

namespace trigrasp::quality {

Vec3 firstEdgeTangent(const Vec3& n) {
    int axis = 0;
    for (int k = 1; k < 3; ++k)
        if (std::abs(n[k]) < std::abs(n[axis])) axis = k;
    return Vec3::Unit(axis).cross(n).normalized();
}

void coneEdges(const Vec3& n, const Vec3& t1, double mu, int m, Vec3* out) {
    const Vec3 t2 = n.cross(t1);
    for (int j = 0; j < m; ++j) {
        const double a = 2.0 * std::numbers::pi * j / m;
        out[j] = n + mu * (std::cos(a) * t1 + std::sin(a) * t2);
    }
}

void checkEdges(int m) {
    if (m < kMinEdges || m > kMaxEdges)
        throw grasp::InputError(
            Text(TG_TEXT("trigrasp::quality", "edges: expected an integer from %1 to %2, got %3"),
                 {std::to_string(kMinEdges), std::to_string(kMaxEdges), std::to_string(m)}));
}

}  // namespace trigrasp::quality
