// Epsilon in the L1 form without building the whole hull (docs/quality.md):
// a supporting hyperplane meets each contact's polygon of edge wrenches in a
// corner, an edge or the whole polygon, so a facet of the hull of the three
// polygons is, in general position, two whole polygons, a polygon with an
// edge and a corner, or three edges: m^3 + 6 m^2 + 3 candidate normals. The
// radius of the ball about the origin inside the hull is at most the
// support in any direction and equal to it at the nearest facet's normal, so
// it is the least support over the candidates. Exact; where a candidate's
// directions are dependent (positions not general), the caller uses Qhull.
#pragma once

#include <limits>
#include <optional>

#include "quality/MinkowskiEpsilon.h"

namespace trigrasp::quality {

/// The least support of the hull of the three polygons over its candidate
/// facet normals (> 0: the origin is strictly inside, by that much), or none
/// when the positions are not general. With BELOW, the search stops at the
/// first candidate whose support is at most BELOW and returns that support
/// (an upper bound of epsilon, at most BELOW): what branch and bound needs
/// to drop a triple. The two-polygon candidates (the axis through two
/// contacts, about which they give no moment) come first, being the cheapest.
std::optional<double> unionInsideDistance(const ConePolygons& p,
                                          double below = -std::numeric_limits<double>::infinity());

}  // namespace trigrasp::quality
