#include "quality/UnionEpsilon.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "quality/PolygonCorners.h"

namespace trigrasp::quality {

namespace {

constexpr double kRank = 1e-9;  // relative to the wrenches' scale: dependent directions

using Vec2 = Eigen::Vector2d;

// Householder reflectors of columns added one by one (6-D): the rank test
// is the size of each column's part outside the span of the earlier ones,
// and the complement of the span comes from the reflectors.
class Reflectors {
public:
    /// Adds V; false when its part outside the current span is at most TOL.
    bool add(Wrench6 v, double tol) {
        for (int k = 0; k < count_; ++k) v -= 2.0 * h_[k].dot(v) * h_[k];
        const int k = count_;
        const double norm = v.tail(6 - k).norm();
        if (norm <= tol) return false;
        Wrench6 w = Wrench6::Zero();
        w.tail(6 - k) = v.tail(6 - k);
        w[k] += w[k] > 0.0 ? norm : -norm;
        h_[k] = w.normalized();
        ++count_;
        return true;
    }
    /// Unit vector T of an orthonormal basis of the complement (T < 6 - count).
    Wrench6 complement(int t) const {
        Wrench6 x = Wrench6::Unit(count_ + t);
        for (int k = count_ - 1; k >= 0; --k) x -= 2.0 * h_[k].dot(x) * h_[k];
        return x;
    }

private:
    std::array<Wrench6, 5> h_;
    int count_ = 0;
};

// The three polygons, their corners, and the support of their hull along a
// direction given by its components along every polygon's a, b and c.
struct Polygons {
    const ConePolygons& p;
    int m;
    PolygonCorners corners;
    std::array<std::array<Wrench6, kMaxEdges>, 3> vertex;
    double scale = 0.0;

    explicit Polygons(const ConePolygons& polygons)
        : p(polygons), m(polygons.m), corners(polygons.m) {
        for (int i = 0; i < 3; ++i) {
            for (int j = 0; j < m; ++j)
                vertex[i][j] = p.a[i] + corners.cosine(j) * p.b[i] + corners.sine(j) * p.c[i];
            scale = std::max({scale, p.a[i].norm(), p.b[i].norm(), p.c[i].norm()});
        }
    }

    Wrench6 edge(int i, int j) const { return vertex[i][(j + 1) % m] - vertex[i][j]; }

    // The smaller of the hull's supports along U and -U, from S_i = u.a_i,
    // B_i = u.b_i and G_i = u.c_i.
    double both(const double* s, const double* b, const double* g) const {
        double up = -std::numeric_limits<double>::infinity(), down = up;
        for (int i = 0; i < 3; ++i) {
            double hi = 0.0, lo = 0.0;
            corners.extent(b[i], g[i], hi, lo);
            up = std::max(up, s[i] + hi);
            down = std::max(down, -s[i] - lo);
        }
        return std::min(up, down);
    }
};

// The components of every polygon's a, b, c along an orthonormal basis Q
// (K vectors): direction u = Q n then has u.a_i = n . A[i].
template <int K>
struct Projected {
    using V = Eigen::Matrix<double, K, 1>;
    std::array<V, 3> a, b, c;

    Projected(const ConePolygons& p, const std::array<Wrench6, K>& q) {
        for (int i = 0; i < 3; ++i)
            for (int k = 0; k < K; ++k) {
                a[i][k] = q[k].dot(p.a[i]);
                b[i][k] = q[k].dot(p.b[i]);
                c[i][k] = q[k].dot(p.c[i]);
            }
    }
    V corner(const Polygons& p, int i, int j) const {
        return a[i] + p.corners.cosine(j) * b[i] + p.corners.sine(j) * c[i];
    }
    // Support of the hull along the unit direction Q n / |n|.
    double both(const Polygons& p, const V& n, double norm) const {
        double s[3], bb[3], g[3];
        for (int i = 0; i < 3; ++i) {
            s[i] = n.dot(a[i]);
            bb[i] = n.dot(b[i]);
            g[i] = n.dot(c[i]);
        }
        return p.both(s, bb, g) / norm;
    }
};

template <int K>
std::array<Wrench6, K> complementBasis(const Reflectors& r) {
    std::array<Wrench6, K> q;
    for (int k = 0; k < K; ++k) q[k] = r.complement(k);
    return q;
}

// The search with its running least support; stops once that is at most BELOW.
class Search {
public:
    Search(const ConePolygons& cp, double below) : p_(cp), below_(below), tol_(kRank * p_.scale) {}

    std::optional<double> run() {
        const ConePolygons& cp = p_.p;
        std::array<Reflectors, 3> base;
        for (int a = 0; a < 3; ++a)
            if (!base[a].add(cp.b[a], tol_) || !base[a].add(cp.c[a], tol_)) return std::nullopt;
        // Two whole polygons. When their planes do not span 5 dimensions
        // (parallel normals: two contacts on one flat face), a hyperplane
        // through both is not one; a facet through both then also meets the
        // third polygon and is among the next candidates (which contain a
        // whole polygon and an edge of the other).
        for (int a = 0; a < 3; ++a) {
            const int b = (a + 1) % 3;
            Reflectors r = base[a];
            if (!r.add(cp.b[b], tol_) || !r.add(cp.c[b], tol_)) continue;
            lastNormal(complementBasis<2>(r), cp.a[b] - cp.a[a]);
            if (done_) return least_;
        }
        // A whole polygon A, edge J of B and corner K of C.
        for (int a = 0; a < 3; ++a)
            for (int b = 0; b < 3; ++b) {
                if (b == a) continue;
                if (!polygonEdgeCorner(base[a], a, b, 3 - a - b)) return std::nullopt;
                if (done_) return least_;
            }
        // Edges J, K, L of the three polygons.
        for (int j = 0; j < p_.m; ++j) {
            Reflectors r;
            if (!r.add(p_.edge(0, j), tol_)) return std::nullopt;
            for (int k = 0; k < p_.m; ++k) {
                if (!threeEdges(r, j, k)) return std::nullopt;
                if (done_) return least_;
            }
        }
        return least_;
    }

private:
    // A candidate n (length H) whose plane is at T * H along n from the
    // origin: if it is a facet, its outward normal is the side to which the
    // projection onto a polygon it meets in an edge points (SIDE: n . that
    // edge's outward normal), and its support there is the plane's signed
    // distance d; its value is then at most d. The facet of least signed
    // distance (epsilon when the origin is inside, negative when outside)
    // decides the search, so a candidate whose d is at least the least value
    // found so far can be passed over: it is no facet, or not that one.
    bool skip(double t, double side, double h) const {
        if (side == 0.0) return false;
        return (side > 0.0 ? t : -t) >= least_ * h;
    }

    void offer(double v) {
        least_ = std::min(least_, v);
        done_ = least_ <= below_;
    }

    // The normal of the 2-D span Q orthogonal to W.
    bool lastNormal(const std::array<Wrench6, 2>& q, const Wrench6& w) {
        const double x = w.dot(q[0]), y = w.dot(q[1]), h = std::hypot(x, y);
        if (h <= tol_) return false;
        const Projected<2> pr(p_.p, q);
        offer(pr.both(p_, Vec2(y, -x), h));
        return true;
    }

    bool polygonEdgeCorner(const Reflectors& base, int a, int b, int c) {
        const ConePolygons& cp = p_.p;
        for (int j = 0; j < p_.m; ++j) {
            Reflectors r = base;
            if (!r.add(p_.edge(b, j), tol_) || !r.add(p_.vertex[b][j] - cp.a[a], tol_))
                return false;
            const Projected<2> pr(cp, complementBasis<2>(r));
            const auto& o = p_.corners.outward(j);
            const Vec2 outward = o[0] * pr.b[b] + o[1] * pr.c[b];
            for (int k = 0; k < p_.m; ++k) {
                const Vec2 w = pr.corner(p_, c, k) - pr.a[a];
                const double h = w.norm();
                if (h <= tol_) return false;
                const Vec2 n(w.y(), -w.x());
                if (skip(n.dot(pr.a[a]), n.dot(outward), h)) continue;
                offer(pr.both(p_, n, h));
                if (done_) return true;
            }
        }
        return true;
    }

    bool threeEdges(const Reflectors& first, int j, int k) {
        Reflectors r = first;
        if (!r.add(p_.edge(1, k), tol_) || !r.add(p_.vertex[1][k] - p_.vertex[0][j], tol_))
            return false;
        const Projected<3> pr(p_.p, complementBasis<3>(r));
        const Eigen::Vector3d origin = pr.corner(p_, 0, j);
        const auto& o = p_.corners.outward(j);
        const Eigen::Vector3d outward = o[0] * pr.b[0] + o[1] * pr.c[0];
        std::array<Eigen::Vector3d, kMaxEdges> corner;
        for (int l = 0; l < p_.m; ++l) corner[l] = pr.corner(p_, 2, l);
        const double tiny = tol_ * p_.scale;
        for (int l = 0; l < p_.m; ++l) {
            const Eigen::Vector3d e = corner[(l + 1) % p_.m] - corner[l];
            const Eigen::Vector3d n = e.cross(corner[l] - origin);
            const double h = n.norm();
            if (h <= tiny) return false;
            if (skip(n.dot(origin), n.dot(outward), h)) continue;
            offer(pr.both(p_, n, h));
            if (done_) return true;
        }
        return true;
    }

    Polygons p_;
    double below_, tol_;
    double least_ = std::numeric_limits<double>::infinity();
    bool done_ = false;
};

}  // namespace

std::optional<double> unionInsideDistance(const ConePolygons& cp, double below) {
    return Search(cp, below).run();
}

}  // namespace trigrasp::quality
