// Points on a triangle mesh's surface, area-weighted and seeded: the
// candidate contacts of grasp synthesis and the perturbed contacts of the
// robust measures (docs/quality.md).
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "grasp/GraspTypes.h"

namespace trigrasp::quality {

struct SurfacePoint {
    grasp::Vec3 position = grasp::Vec3::Zero();
    grasp::Vec3 normalInward = grasp::Vec3::UnitZ();  ///< the triangle's, unit
    std::uint32_t triangle = 0;
};

/// COUNT points, each on a triangle drawn with probability proportional to
/// its area and uniform on it, from a std::mt19937_64 seeded with SEED; the
/// normal is the triangle's inward unit normal (triangles are wound
/// counter-clockwise seen from outside). Triangles of zero area are never
/// drawn. The same inputs give the same points on every machine.
std::vector<SurfacePoint> sampleSurface(const std::vector<grasp::Vec3>& vertices,
                                        const std::vector<std::array<std::uint32_t, 3>>& triangles,
                                        int count, std::uint64_t seed);

}  // namespace trigrasp::quality
