// The linearised friction cone of one contact: m edges of unit normal force
// (docs/quality.md, "Friction cone").
#pragma once

#include "quality/QualityTypes.h"

namespace trigrasp::quality {

/// The unit tangent of a contact's first cone edge: the coordinate axis least
/// aligned with the unit normal N (the lowest index on a tie), crossed with N
/// and normalised. Stated with every result so that the edges can be rebuilt.
Vec3 firstEdgeTangent(const Vec3& n);

/// Edge j of M (j = 0..M-1): n + mu (cos(2 pi j / M) t1 + sin(2 pi j / M) t2),
/// t2 = n x t1, with N a unit normal and T1 its first tangent. OUT holds M.
void coneEdges(const Vec3& n, const Vec3& t1, double mu, int m, Vec3* out);

/// Throws InputError unless M is within kMinEdges..kMaxEdges.
void checkEdges(int m);

}  // namespace trigrasp::quality
