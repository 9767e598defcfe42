// Epsilon in the L-infinity form without building the Minkowski sum's hull
// (docs/quality.md): each contact's edge wrenches are the vertices of a
// polygon in a plane of wrench space, a facet of the sum of three such
// polygons is the sum of two whole polygons and an edge of the third (the
// planes in general position), so its normal is orthogonal to two planes and
// one edge: 3m candidate normals, plus the normal of all three planes when
// they span only five dimensions. The support function of the sum is the sum
// of the polygons' supports, and the distance from the origin to the sum's
// boundary is the least support over those normals. Exact; O(m^2).
#pragma once

#include <array>
#include <optional>

#include "quality/QualityTypes.h"

namespace trigrasp::quality {

/// Vertex j of contact i's polygon: a_i + cos(2 pi j / m) b_i + sin(2 pi j / m) c_i.
struct ConePolygons {
    std::array<Wrench6, 3> a, b, c;
    int m = kDefaultEdges;
};

/// The least support of the Minkowski sum over its facet normals: > 0 when
/// the origin is strictly inside, the inside distance then. None when two
/// contacts' planes share a direction (the facets are then of other kinds):
/// the caller falls back to the hull of the m^3 sums.
std::optional<double> minkowskiInsideDistance(const ConePolygons& p);

}  // namespace trigrasp::quality
