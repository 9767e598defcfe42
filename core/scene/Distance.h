// Exact closest-point queries in double precision for the collision world:
// point-triangle, segment-segment, segment-triangle (with the core
// penetration depth when the segment crosses the triangle), segment-box and
// ray-triangle. Header-only so the per-triangle loops inline.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>

namespace trigrasp::scene::geom {

using Vec = Eigen::Vector3d;

/// Closest point of triangle ABC to P (Voronoi regions of the vertices, edges, face).
inline Vec closestOnTriangle(const Vec& p, const Vec& a, const Vec& b, const Vec& c) {
    const Vec ab = b - a, ac = c - a, ap = p - a;
    const double d1 = ab.dot(ap), d2 = ac.dot(ap);
    if (d1 <= 0 && d2 <= 0) return a;
    const Vec bp = p - b;
    const double d3 = ab.dot(bp), d4 = ac.dot(bp);
    if (d3 >= 0 && d4 <= d3) return b;
    const double vc = d1 * d4 - d3 * d2;
    if (vc <= 0 && d1 >= 0 && d3 <= 0) return a + (d1 / (d1 - d3)) * ab;
    const Vec cp = p - c;
    const double d5 = ab.dot(cp), d6 = ac.dot(cp);
    if (d6 >= 0 && d5 <= d6) return c;
    const double vb = d5 * d2 - d1 * d6;
    if (vb <= 0 && d2 >= 0 && d6 <= 0) return a + (d2 / (d2 - d6)) * ac;
    const double va = d3 * d6 - d5 * d4;
    if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0)
        return b + ((d4 - d3) / ((d4 - d3) + (d5 - d6))) * (c - b);
    const double denom = 1.0 / (va + vb + vc);
    return a + ab * (vb * denom) + ac * (vc * denom);
}

/// Closest points of segments P0P1 and Q0Q1 (either may be a point); returns the squared distance.
inline double closestSegmentSegment(const Vec& p0, const Vec& p1, const Vec& q0, const Vec& q1,
                                    Vec& onP, Vec& onQ) {
    const Vec d1 = p1 - p0, d2 = q1 - q0, r = p0 - q0;
    const double a = d1.squaredNorm(), e = d2.squaredNorm(), f = d2.dot(r);
    constexpr double tiny = 1e-300;
    double s = 0, t = 0;
    if (a <= tiny && e <= tiny) {
        s = t = 0;
    } else if (a <= tiny) {
        t = std::clamp(f / e, 0.0, 1.0);
    } else {
        const double c = d1.dot(r);
        if (e <= tiny) {
            s = std::clamp(-c / a, 0.0, 1.0);
        } else {
            const double b = d1.dot(d2), denom = a * e - b * b;
            s = denom > 0 ? std::clamp((b * f - c * e) / denom, 0.0, 1.0) : 0.0;
            t = (b * s + f) / e;
            if (t < 0) {
                t = 0;
                s = std::clamp(-c / a, 0.0, 1.0);
            } else if (t > 1) {
                t = 1;
                s = std::clamp((b - c) / a, 0.0, 1.0);
            }
        }
    }
    onP = p0 + s * d1;
    onQ = q0 + t * d2;
    return (onP - onQ).squaredNorm();
}

/// Where segment P0P1 crosses triangle ABC (closed), if it does.
inline bool segmentCrossesTriangle(const Vec& p0, const Vec& p1, const Vec& a, const Vec& b,
                                   const Vec& c, Vec& at) {
    const Vec d = p1 - p0, e1 = b - a, e2 = c - a;
    const Vec n = e1.cross(e2);
    const double s0 = n.dot(p0 - a), s1 = n.dot(p1 - a);
    if ((s0 > 0 && s1 > 0) || (s0 < 0 && s1 < 0)) return false;
    if (s0 == s1) return false;  // in the plane (both zero): the edge tests find the distance 0
    const double t = s0 / (s0 - s1);
    at = p0 + t * d;
    // Inside test with the edge normals in the triangle's plane.
    const Vec q = at - a;
    const double d00 = e1.dot(e1), d01 = e1.dot(e2), d11 = e2.dot(e2), d20 = q.dot(e1),
                 d21 = q.dot(e2);
    const double den = d00 * d11 - d01 * d01;
    if (!(den > 0)) return false;
    const double v = (d11 * d20 - d01 * d21) / den, w = (d00 * d21 - d01 * d20) / den;
    return v >= 0 && w >= 0 && v + w <= 1;
}

struct SegmentTriangle {
    double distance = 0;   ///< between the segment and the triangle, 0 when they cross
    double coreDepth = 0;  ///< when they cross: the smallest translation that separates them
    Vec onSegment = Vec::Zero(), onTriangle = Vec::Zero();
};

/// Separating-axis overlap of segment and triangle along AXIS (unit).
inline double overlapAlong(const Vec& axis, const Vec& p0, const Vec& p1, const Vec& a,
                           const Vec& b, const Vec& c) {
    const double s0 = axis.dot(p0), s1 = axis.dot(p1);
    const double ta = axis.dot(a), tb = axis.dot(b), tc = axis.dot(c);
    const double smin = std::min(s0, s1), smax = std::max(s0, s1);
    const double tmin = std::min({ta, tb, tc}), tmax = std::max({ta, tb, tc});
    return std::min(smax - tmin, tmax - smin);
}

/// Exact distance between segment P0P1 and triangle ABC with the closest points;
/// when they cross, the penetration depth of the segment in the triangle (the
/// smallest overlap over the face normals of their Minkowski difference: the
/// triangle's normal and the segment crossed with each edge).
inline SegmentTriangle segmentTriangle(const Vec& p0, const Vec& p1, const Vec& a, const Vec& b,
                                       const Vec& c) {
    SegmentTriangle r;
    Vec at;
    if (segmentCrossesTriangle(p0, p1, a, b, c, at)) {
        r.onSegment = r.onTriangle = at;
        const Vec d = p1 - p0;
        const Vec n = (b - a).cross(c - a);
        double depth = std::numeric_limits<double>::infinity();
        const double nn = n.norm();
        if (nn > 0) depth = overlapAlong(n / nn, p0, p1, a, b, c);
        const Vec edges[3] = {b - a, c - b, a - c};
        for (const Vec& e : edges) {
            const Vec axis = d.cross(e);
            const double len = axis.norm();
            if (len > 1e-12 * d.norm() * e.norm())
                depth = std::min(depth, overlapAlong(axis / len, p0, p1, a, b, c));
        }
        r.coreDepth = std::max(0.0, std::isfinite(depth) ? depth : 0.0);
        return r;
    }
    double best = std::numeric_limits<double>::infinity();
    auto consider = [&](const Vec& s, const Vec& t) {
        const double d2 = (s - t).squaredNorm();
        if (d2 < best) best = d2, r.onSegment = s, r.onTriangle = t;
    };
    consider(p0, closestOnTriangle(p0, a, b, c));
    consider(p1, closestOnTriangle(p1, a, b, c));
    const Vec* corners[4] = {&a, &b, &c, &a};
    for (int k = 0; k < 3; ++k) {
        Vec s, t;
        closestSegmentSegment(p0, p1, *corners[k], *corners[k + 1], s, t);
        consider(s, t);
    }
    r.distance = std::sqrt(best);
    return r;
}

/// Squared distance from segment A + t D (t in [0, 1]) to the box [LO, HI]:
/// the squared distance is convex and piecewise quadratic in t, with pieces
/// that change where a coordinate enters or leaves the box's slab.
inline double segmentBoxDistanceSquared(const Vec& a, const Vec& d, const Vec& lo, const Vec& hi) {
    double ts[8];
    int n = 0;
    ts[n++] = 0.0;
    for (int i = 0; i < 3; ++i) {
        if (d[i] == 0) continue;
        for (double bound : {lo[i], hi[i]}) {
            const double t = (bound - a[i]) / d[i];
            if (t > 0 && t < 1) ts[n++] = t;
        }
    }
    for (int k = 2; k < n; ++k)  // insertion sort of at most six breakpoints
        for (int j = k; j > 1 && ts[j] < ts[j - 1]; --j) std::swap(ts[j], ts[j - 1]);
    ts[n++] = 1.0;
    double best = std::numeric_limits<double>::infinity();
    for (int k = 0; k + 1 < n; ++k) {
        const double t0 = ts[k], t1 = ts[k + 1], mid = 0.5 * (t0 + t1);
        double sdd = 0, sdo = 0;
        double off[3] = {0, 0, 0};
        bool active[3] = {false, false, false};
        for (int i = 0; i < 3; ++i) {
            const double p = a[i] + mid * d[i];
            if (p < lo[i])
                off[i] = a[i] - lo[i], active[i] = true;
            else if (p > hi[i])
                off[i] = a[i] - hi[i], active[i] = true;
            if (active[i]) sdd += d[i] * d[i], sdo += d[i] * off[i];
        }
        const double t = sdd > 0 ? std::clamp(-sdo / sdd, t0, t1) : t0;
        double f = 0;
        for (int i = 0; i < 3; ++i)
            if (active[i]) f += (off[i] + t * d[i]) * (off[i] + t * d[i]);
        best = std::min(best, f);
        if (best == 0) break;
    }
    return best;
}

/// Ray O + t D (t > 0) against triangle ABC (Moller-Trumbore); the hit parameter or a negative
/// number.
inline double rayTriangle(const Vec& o, const Vec& d, const Vec& a, const Vec& b, const Vec& c) {
    const Vec e1 = b - a, e2 = c - a, p = d.cross(e2);
    const double det = e1.dot(p);
    if (det == 0) return -1;
    const double inv = 1.0 / det;
    const Vec s = o - a;
    const double u = s.dot(p) * inv;
    if (u < 0 || u > 1) return -1;
    const Vec q = s.cross(e1);
    const double v = d.dot(q) * inv;
    if (v < 0 || u + v > 1) return -1;
    const double t = e2.dot(q) * inv;
    return t > 0 ? t : -1;
}

}  // namespace trigrasp::scene::geom
