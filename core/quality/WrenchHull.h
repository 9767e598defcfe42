// The convex hull of points in 6-D wrench space by Qhull's reentrant library
// (libqhull_r): the distance from the origin to its nearest facet and its
// volume. One context per object, reused across calls; not thread-safe (one
// WrenchHull per thread).
#pragma once

#include <cstdio>
#include <memory>

namespace trigrasp::quality {

struct HullResult {
    /// False when Qhull found no 6-D hull (the points lie in a hyperplane or
    /// fewer than 7 of them): the origin is then not strictly inside.
    bool fullDimensional = false;
    /// min over facets of the origin's distance inside the facet: > 0 when
    /// the origin is strictly inside, <= 0 otherwise.
    double insideDistance = 0.0;
    double volume = 0.0;  ///< when asked for
};

class WrenchHull {
public:
    WrenchHull();
    ~WrenchHull();
    WrenchHull(const WrenchHull&) = delete;
    WrenchHull& operator=(const WrenchHull&) = delete;

    /// POINTS: COUNT rows of 6 coordinates, row after row.
    HullResult compute(const double* points, int count, bool withVolume);

private:
    struct Context;
    std::unique_ptr<Context> qh_;
    std::FILE* quiet_ = nullptr;  ///< Qhull's messages go here (/dev/null)
};

}  // namespace trigrasp::quality
