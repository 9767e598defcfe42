#include "quality/SurfaceSamples.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <random>
#include <string>

namespace trigrasp::quality {

namespace {

// A uniform double in [0, 1) from 53 random bits: the same on every
// standard library (std::uniform_real_distribution is not specified bit for bit).
double unit(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

}  // namespace

std::vector<SurfacePoint> sampleSurface(const std::vector<grasp::Vec3>& vertices,
                                        const std::vector<std::array<std::uint32_t, 3>>& triangles,
                                        int count, std::uint64_t seed) {
    std::vector<double> cumulative(triangles.size());
    double total = 0.0;
    for (std::size_t t = 0; t < triangles.size(); ++t) {
        const auto& tri = triangles[t];
        total +=
            0.5 *
            (vertices[tri[1]] - vertices[tri[0]]).cross(vertices[tri[2]] - vertices[tri[0]]).norm();
        cumulative[t] = total;
    }
    if (count < 0 || !(total > 0.0) || !std::isfinite(total))
        throw grasp::InputError(
            Text(TG_TEXT("trigrasp::quality",
                         "surface samples: expected a mesh with a positive finite area and a "
                         "count >= 0, got area %1 and count %2"),
                 {grasp::formatNumber(total), std::to_string(count)}));
    std::mt19937_64 rng(seed);
    std::vector<SurfacePoint> out;
    out.reserve(static_cast<std::size_t>(count));
    for (int s = 0; s < count; ++s) {
        const double pick = unit(rng) * total;
        auto t = static_cast<std::size_t>(
            std::upper_bound(cumulative.begin(), cumulative.end(), pick) - cumulative.begin());
        t = std::min(t, triangles.size() - 1);
        const auto& tri = triangles[t];
        const grasp::Vec3 &a = vertices[tri[0]], &b = vertices[tri[1]], &c = vertices[tri[2]];
        // Uniform on the triangle: sqrt of one number for the distance from A.
        const double r1 = std::sqrt(unit(rng)), r2 = unit(rng);
        SurfacePoint p;
        p.position = (1.0 - r1) * a + r1 * (1.0 - r2) * b + r1 * r2 * c;
        p.normalInward = -(b - a).cross(c - a).normalized();
        p.triangle = static_cast<std::uint32_t>(t);
        out.push_back(p);
    }
    return out;
}

}  // namespace trigrasp::quality
