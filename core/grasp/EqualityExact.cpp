// Eqs 8-11 solved by enumeration (docs/algorithm.md, "Initial grasping
// force"). On the directions of lambda the feasible set is a convex polygon
// (the six wedge sides), and eq 8 over |Fg|^2 is a smooth function of the
// direction. Its minimum is at one of:
//  * a zero inside: three equal magnitudes. Internal forces of three contacts
//    meet in one point c, and equal magnitudes summing to zero are 120
//    degrees apart, so c is one of the two isogonic centres of the triangle
//    (the lines from each contact to the apex of the equilateral triangle
//    erected on the opposite side, outwards or inwards, meet there);
//  * a stationary point on a side (one wedge side active): a 1-D problem on
//    an arc, sampled and then solved by safeguarded Newton on its derivative;
//  * a corner (two sides active).
// Inside, eq 8 over |Fg|^2 is a function of (|f1|, |f2|, |f3|) whose only
// stationary point in the positive octant is the zero, so a stationary point
// with a positive value needs the map lambda -> (|f1|, |f2|, |f3|) to fold:
// the lines' common point on the triangle's circumcircle. Such a minimum was
// never lower than the sides' in 10^5 random grasps (a damped Newton search
// from the polygon's centre never improved on them), and it is not searched.
#include "grasp/EqualityExact.h"

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <cmath>

namespace trigrasp::grasp {
namespace {

constexpr double kOnSide = 1e-12;  // |a_k . l| for a unit l on side k (rows are O(1))

struct Best {
    Vec3 lambda = Vec3::Zero();
    double ratio = 1e300;
    void offer(const Vec3& l, double r) {
        if (r < ratio) {
            ratio = r;
            lambda = l;
        }
    }
};

bool inside(const PlaneGrasp& g, const Vec3& l, double tol) {
    return (g.wedge * l).minCoeff() >= -tol * l.norm();
}

}  // namespace

Polygon feasiblePolygon(const PlaneGrasp& g) {
    Polygon poly;
    if (!g.hasWedges) return poly;
    auto& out = poly.rays;
    int& n = poly.count;
    for (int a = 0; a < 6; ++a)
        for (int b = a + 1; b < 6; ++b) {
            Vec3 v = g.wedge.row(a).transpose().cross(g.wedge.row(b).transpose());
            const double len = v.norm();
            if (!(len > 1e-14)) continue;
            v /= len;
            for (const double sign : {1.0, -1.0}) {
                const Vec3 d = sign * v;
                const Eigen::Matrix<double, 6, 1> s = g.wedge * d;
                if (s.minCoeff() < -kOnSide) continue;
                unsigned sides = 0;
                for (int k = 0; k < 6; ++k)
                    if (s[k] <= kOnSide) sides |= 1u << k;
                bool seen = false;
                for (int i = 0; i < n && !seen; ++i) seen = (out[i].dir - d).norm() < 1e-12;
                if (!seen) out[n++] = {d, sides};
            }
        }
    for (int i = 0; i < n; ++i) poly.centre += out[i].dir;
    if (n > 0) poly.centre.normalize();
    return poly;
}

namespace {

// Eq 8 over |Fg|^2 along l(psi) = cos(psi) u + sin(psi) w: value and first
// two derivatives in psi.
struct ArcValue {
    double r, dr, ddr;
};

ArcValue alongArc(const PlaneGrasp& g, const Vec3& u, const Vec3& w, double psi) {
    const double c = std::cos(psi), s = std::sin(psi);
    Vec3 m, dm, ddm;
    for (int j = 0; j < 3; ++j) {
        const Vec2 f = g.force[j] * (c * u + s * w), df = g.force[j] * (c * w - s * u);
        m[j] = f.norm();
        dm[j] = f.dot(df) / m[j];
        ddm[j] = (df.squaredNorm() - f.squaredNorm()) / m[j] - dm[j] * dm[j] / m[j];
    }
    // eq 8 = m^T A m with A = [2 -1 -1; -1 1 0; -1 0 1]
    const Vec3 am(2 * m[0] - m[1] - m[2], m[1] - m[0], m[2] - m[0]);
    const Vec3 adm(2 * dm[0] - dm[1] - dm[2], dm[1] - dm[0], dm[2] - dm[0]);
    const double q = m.dot(am), dq = 2 * am.dot(dm), ddq = 2 * (dm.dot(adm) + am.dot(ddm));
    const double t = m.squaredNorm(), dt = 2 * m.dot(dm), ddt = 2 * (dm.squaredNorm() + m.dot(ddm));
    const double num = dq * t - q * dt;
    return {q / t, num / (t * t), (ddq * t - q * ddt) / (t * t) - 2 * dt * num / (t * t * t)};
}

// The smallest stationary point of the arc between lo and hi (its derivative
// changes sign from - to + there, or the sample in between is lowest).
double minimiseOnArc(const PlaneGrasp& g, const Vec3& u, const Vec3& w, double lo, double hi,
                     double psi) {
    for (int it = 0; it < 60; ++it) {
        const ArcValue v = alongArc(g, u, w, psi);
        if (v.dr == 0) return psi;
        if (v.ddr > 0) {
            const double newton = psi - v.dr / v.ddr;
            // converged: the Newton step is at round-off (it may touch the bracket's end)
            if (std::abs(newton - psi) <= 4e-16 * (1 + std::abs(psi))) return newton;
        }
        if (v.dr > 0)
            hi = psi;
        else
            lo = psi;
        double next = v.ddr > 0 ? psi - v.dr / v.ddr : 0.5 * (lo + hi);
        if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
        psi = next;
        if (hi - lo <= 4e-16 * (1 + std::abs(psi))) break;
    }
    return psi;
}

void searchSide(const PlaneGrasp& g, const Ray& a, const Ray& b, Best& best) {
    const Vec3 u = a.dir;
    const Vec3 w = (b.dir - b.dir.dot(u) * u).normalized();
    const double end = std::atan2(b.dir.dot(w), b.dir.dot(u));
    constexpr int kSamples = 17;
    ArcValue v[kSamples];
    for (int i = 0; i < kSamples; ++i) v[i] = alongArc(g, u, w, end * i / (kSamples - 1));
    // every local minimum lies where the derivative goes from - to +
    for (int i = 0; i + 1 < kSamples; ++i) {
        if (!(v[i].dr < 0 && v[i + 1].dr >= 0)) continue;
        const double lo = end * i / (kSamples - 1), hi = end * (i + 1) / (kSamples - 1);
        const double psi = minimiseOnArc(g, u, w, lo, hi, v[i].r < v[i + 1].r ? lo : hi);
        const Vec3 l = std::cos(psi) * u + std::sin(psi) * w;
        best.offer(l, equalityRatio(g, l));
    }
}

// Three unit forces along the lines from the contacts to c, signed to sum to
// zero: the lambda of equal magnitudes through c, if there is one.
bool equalThrough(const PlaneGrasp& g, const Vec2& c, Vec3& lambda) {
    // c at a contact (its triangle angle is exactly 120 degrees): that force
    // closes the other two, whatever its line
    Vec2 u[3];
    int at = -1;
    for (int j = 0; j < 3; ++j) {
        const Vec2 d = c - g.points[j];
        if (!(d.norm() > 1e-9 * (g.points[j].norm() + c.norm()))) {
            if (at >= 0) return false;
            at = j;
            continue;
        }
        u[j] = d.normalized();
    }
    const int signs[4][3] = {{1, 1, 1}, {1, 1, -1}, {1, -1, 1}, {-1, 1, 1}};
    int pick = -1;
    double residual = 1e-6;
    for (int s = 0; s < 4; ++s) {
        Vec2 sum = Vec2::Zero();
        for (int j = 0; j < 3; ++j)
            if (j != at) sum += signs[s][j] * u[j];
        const double r = at < 0 ? sum.norm() : std::abs(sum.norm() - 1);
        if (r < residual) {
            residual = r;
            pick = s;
        }
    }
    if (pick < 0) return false;
    if (at >= 0) {
        u[at] = Vec2::Zero();
        for (int j = 0; j < 3; ++j)
            if (j != at) u[at] -= signs[pick][j] * u[j];
        u[at] *= signs[pick][at];
    }
    Eigen::Matrix<double, 6, 3> b;
    Eigen::Matrix<double, 6, 1> f;
    for (int j = 0; j < 3; ++j) {
        b.block<2, 3>(2 * j, 0) = g.force[j];
        f.segment<2>(2 * j) = signs[pick][j] * u[j];
    }
    lambda = (b.transpose() * b).ldlt().solve(b.transpose() * f);
    // Newton on (m1 - m2, m1 - m3, |Fg|^2 - 3): the construction's round-off
    for (int it = 0; it < 3; ++it) {
        Vec3 m;
        Eigen::Matrix3d jm;
        for (int j = 0; j < 3; ++j) {
            const Vec2 fj = g.force[j] * lambda;
            m[j] = fj.norm();
            jm.row(j) = (g.force[j].transpose() * fj).transpose() / m[j];
        }
        Eigen::Matrix3d jac;
        jac.row(0) = jm.row(0) - jm.row(1);
        jac.row(1) = jm.row(0) - jm.row(2);
        jac.row(2) = 2 * (m.transpose() * jm);
        const Vec3 res(m[0] - m[1], m[0] - m[2], m.squaredNorm() - 3);
        lambda -= jac.partialPivLu().solve(res);
    }
    return lambda.allFinite();
}

// The two isogonic centres: lines from each point to the apex of the
// equilateral triangle on the opposite side (outwards or inwards) meet there.
int isogonicCentres(const PlaneGrasp& g, Vec2 out[2]) {
    int n = 0;
    for (const double side : {1.0, -1.0}) {
        Vec2 apex[3];
        for (int j = 0; j < 3; ++j) {
            const Vec2 p = g.points[(j + 1) % 3], q = g.points[(j + 2) % 3];
            const Vec2 mid = 0.5 * (p + q), e = q - p;
            Vec2 perp(-e.y(), e.x());
            if (perp.dot(g.points[j] - mid) > 0) perp = -perp;  // away from the opposite point
            apex[j] = mid + side * std::sqrt(3.0) / 2 * perp;
        }
        // the two best-conditioned of the three lines
        double bestDet = 0;
        Vec2 c = Vec2::Zero();
        for (int a = 0; a < 3; ++a) {
            const int b = (a + 1) % 3;
            const Vec2 da = apex[a] - g.points[a], db = apex[b] - g.points[b];
            Eigen::Matrix2d m;
            m << da, -db;
            const double det = std::abs(m.determinant()) / (da.norm() * db.norm());
            if (det > bestDet) {
                bestDet = det;
                const Vec2 t = m.partialPivLu().solve(g.points[b] - g.points[a]);
                c = g.points[a] + t[0] * da;
            }
        }
        if (bestDet > 1e-9 && c.allFinite()) out[n++] = c;
    }
    return n;
}

}  // namespace

std::optional<Vec3> solveEqualityExact(const PlaneGrasp& g, const Polygon& poly) {
    const auto& rays = poly.rays;
    const int n = poly.count;
    if (n < 2) return std::nullopt;
    Best best;
    for (int i = 0; i < n; ++i) best.offer(rays[i].dir, equalityRatio(g, rays[i].dir));
    for (int k = 0; k < 6; ++k) {
        int on[2], count = 0;
        for (int i = 0; i < n && count < 2; ++i)
            if (rays[i].sides & (1u << k)) on[count++] = i;
        if (count == 2) searchSide(g, rays[on[0]], rays[on[1]], best);
    }
    Vec2 centres[2];
    const int nc = isogonicCentres(g, centres);
    for (int i = 0; i < nc; ++i) {
        Vec3 l;
        if (!equalThrough(g, centres[i], l)) continue;
        for (const double sign : {1.0, -1.0})
            if (inside(g, sign * l, 1e-13))
                best.offer((sign * l).normalized(), equalityRatio(g, sign * l));
    }
    return best.lambda;
}

}  // namespace trigrasp::grasp
