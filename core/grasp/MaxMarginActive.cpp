// The max-margin problem (docs/algorithm.md, "Initial grasping force") by its
// optimality conditions. With margins g_j(lambda) = mu fn_j - |f_t,j| (concave,
// homogeneous) and sum_j fn_j = a . lambda = 1, a point is the optimum of
//   maximise min_j g_j   subject to   a . lambda = 1
// when some margins are equal there and a convex combination of their
// gradients is a multiple of a (KKT; sufficient, the problem is concave).
// Three equal margins: Newton on (g1 - g2, g1 - g3, a.lambda - 1); if one
// multiplier comes out negative, that margin is dropped and Newton solves
// the two-margin conditions. Where a tangential force vanishes the margin
// has a kink and the conditions do not apply: the barrier method decides.
#include <Eigen/LU>
#include <cmath>

#include "grasp/EqualityExact.h"

namespace trigrasp::grasp {
namespace {

struct Margins {
    Eigen::Matrix<double, 1, 3> normal[3];   // mu p_j^T F_j
    Eigen::Matrix<double, 2, 3> tangent[3];  // |tangent lambda| = |f_t,j|
    Vec3 a = Vec3::Zero();                   // sum_j fn_j = a . lambda

    double value(int j, const Vec3& l) const { return normal[j] * l - (tangent[j] * l).norm(); }
    bool smooth(const Vec3& l) const {
        for (int j = 0; j < 3; ++j)
            if (!((tangent[j] * l).norm() > 1e-9 * l.norm())) return false;
        return true;
    }
    Vec3 gradient(int j, const Vec3& l) const {
        const Vec2 w = tangent[j] * l;
        return normal[j].transpose() - tangent[j].transpose() * (w / w.norm());
    }
    Eigen::Matrix3d hessian(int j, const Vec3& l) const {
        const Vec2 w = tangent[j] * l;
        const double len = w.norm();
        const Eigen::Matrix2d proj =
            (Eigen::Matrix2d::Identity() - w * w.transpose() / (len * len)) / len;
        return -tangent[j].transpose() * proj * tangent[j];
    }
};

Margins margins(const PlaneGrasp& g) {
    Margins m;
    for (int j = 0; j < 3; ++j) {
        const double len = g.inPlaneNormal[j].norm();
        const Vec2 along = len > 0 ? Vec2(g.inPlaneNormal[j] / len) : Vec2(1, 0);
        Eigen::Matrix2d l;
        l.row(0) = g.tangentAxis[j].transpose();
        l.row(1) = g.outOfPlane[j] * along.transpose();
        m.normal[j] = g.mu * g.inPlaneNormal[j].transpose() * g.force[j];
        m.tangent[j] = l * g.force[j];
        m.a += g.force[j].transpose() * g.inPlaneNormal[j];
    }
    return m;
}

// Newton with step halving on the residual's norm; converged when the
// residual is at round-off (values are O(|lambda|)).
template <int N, class Residual, class Jacobian>
bool newton(const Margins& m, Eigen::Matrix<double, N, 1>& x, Residual res, Jacobian jac) {
    Eigen::Matrix<double, N, 1> r = res(x);
    for (int it = 0; it < 40; ++it) {
        const double scale = 1 + x.template head<3>().norm();
        if (r.norm() < 1e-14 * scale) return true;
        const Eigen::Matrix<double, N, 1> step = jac(x).partialPivLu().solve(r);
        if (!step.allFinite()) return false;
        double t = 1;
        Eigen::Matrix<double, N, 1> next = x - step, rn = res(next);
        while (t > 1e-3 && !(rn.norm() < r.norm())) {
            t *= 0.5;
            next = x - t * step;
            rn = res(next);
        }
        if (!(rn.norm() < r.norm())) return r.norm() < 1e-12 * scale;
        x = next;
        r = rn;
        if (!m.smooth(x.template head<3>())) return false;
    }
    return false;
}

bool threeEqual(const Margins& m, Vec3& l) {
    auto res = [&](const Vec3& x) {
        return Vec3(m.value(0, x) - m.value(1, x), m.value(0, x) - m.value(2, x), m.a.dot(x) - 1);
    };
    auto jac = [&](const Vec3& x) {
        Eigen::Matrix3d j;
        const Vec3 g0 = m.gradient(0, x);
        j.row(0) = (g0 - m.gradient(1, x)).transpose();
        j.row(1) = (g0 - m.gradient(2, x)).transpose();
        j.row(2) = m.a.transpose();
        return j;
    };
    return m.smooth(l) && newton<3>(m, l, res, jac);
}

// Two margins i, j equal and w grad g_i + (1 - w) grad g_j = nu a:
// unknowns x = (lambda, w, nu).
bool twoEqual(const Margins& m, int i, int j, Vec3& l, double& w) {
    using Vec5 = Eigen::Matrix<double, 5, 1>;
    if (!m.smooth(l)) return false;
    Vec5 x;
    x << l, w, (w * m.gradient(i, l) + (1 - w) * m.gradient(j, l)).dot(m.a) / m.a.squaredNorm();
    auto res = [&](const Vec5& v) {
        const Vec3 y = v.head<3>();
        Vec5 r;
        r << m.value(i, y) - m.value(j, y), m.a.dot(y) - 1,
            v[3] * m.gradient(i, y) + (1 - v[3]) * m.gradient(j, y) - v[4] * m.a;
        return r;
    };
    auto jac = [&](const Vec5& v) {
        const Vec3 y = v.head<3>(), gi = m.gradient(i, y), gj = m.gradient(j, y);
        Eigen::Matrix<double, 5, 5> jm = Eigen::Matrix<double, 5, 5>::Zero();
        jm.block<1, 3>(0, 0) = (gi - gj).transpose();
        jm.block<1, 3>(1, 0) = m.a.transpose();
        jm.block<3, 3>(2, 0) = v[3] * m.hessian(i, y) + (1 - v[3]) * m.hessian(j, y);
        jm.block<3, 1>(2, 3) = gi - gj;
        jm.block<3, 1>(2, 4) = -m.a;
        return jm;
    };
    if (!newton<5>(m, x, res, jac)) return false;
    l = x.head<3>();
    w = x[3];
    return true;
}

MaxMarginResult result(const Margins& m, const PlaneGrasp& g, const Vec3& l) {
    MaxMarginResult r;
    r.lambda = l.cwiseQuotient(g.columns);
    r.margin = 1e300;
    for (int j = 0; j < 3; ++j) {
        r.margins[j] = m.value(j, l);
        r.margin = std::min(r.margin, r.margins[j]);
    }
    for (int j = 0; j < 3; ++j)
        if (r.margins[j] == r.margin) {
            r.worstContact = j + 1;
            break;
        }
    return r;
}

}  // namespace

std::optional<MaxMarginResult> maxMarginActive(const PlaneGrasp& g, const Vec3& start) {
    const Margins m = margins(g);
    if (!(m.a.dot(start) > 0)) return std::nullopt;
    const Vec3 l0 = start / m.a.dot(start);
    constexpr double kSign = 1e-9;  // multipliers are O(1) weights summing to 1
    Vec3 l = l0;
    if (threeEqual(m, l)) {
        // multipliers: sum_j w_j grad g_j = nu a, sum_j w_j = 1
        Eigen::Matrix4d kkt;
        for (int j = 0; j < 3; ++j) kkt.block<3, 1>(0, j) = m.gradient(j, l);
        kkt.block<3, 1>(0, 3) = -m.a;
        kkt.row(3) << 1, 1, 1, 0;
        const Eigen::Vector4d w = kkt.partialPivLu().solve(Eigen::Vector4d(0, 0, 0, 1));
        if (w.allFinite() && w.head<3>().minCoeff() >= -kSign) return result(m, g, l);
    }
    // two equal margins, the third above them
    for (int drop = 0; drop < 3; ++drop) {
        const int i = (drop + 1) % 3, j = (drop + 2) % 3;
        l = l0;
        double weight = 0.5;
        if (!twoEqual(m, i, j, l, weight)) continue;
        if (weight < -kSign || weight > 1 + kSign) continue;
        if (m.value(drop, l) < m.value(i, l) - 1e-12 * (1 + l.norm())) continue;
        return result(m, g, l);
    }
    return std::nullopt;
}

MaxMarginResult maxMarginFast(const PlaneGrasp& g, const Polygon& poly) {
    if (poly.count >= 3)
        if (const auto r = maxMarginActive(g, poly.centre)) return *r;
    return maxMarginBarrier(g);
}

}  // namespace trigrasp::grasp
