// The max-margin problem (docs/algorithm.md, "Initial grasping force") as a
// small second-order-cone program, solved by a log-barrier method:
//   maximise t  over (y, t, s)
//   subject to  t <= mu fn_j(y) - s_j,  |f_t,j(y)| <= s_j   (j = 1..3),
// where lambda = origin + Z y spans the internal forces with sum_j fn_j = 1.
// The cone form |f_t| <= s keeps the barrier smooth where a tangential
// force vanishes (a normal in the contact plane, a force along it), the
// kink of min_j (mu fn_j - |f_t,j|) that a Newton method on the margins
// themselves cannot cross. Every iterate is strictly feasible, so the
// margin at the last one is a lower bound of the optimum; the barrier
// weight is raised until the duality gap (9 / weight) is below 1e-14.
#include <Eigen/Cholesky>
#include <Eigen/Geometry>
#include <cmath>

#include "grasp/EqualityExact.h"

namespace trigrasp::grasp {
namespace {

using Vec6 = Eigen::Matrix<double, 6, 1>;
using Mat6 = Eigen::Matrix<double, 6, 6>;

struct Affine {
    double fn0[3];  // fn_j = fn0 + fnY . y
    Eigen::Vector2d fnY[3];
    Eigen::Vector2d w0[3];  // f_t,j coordinates = w0 + wY y
    Eigen::Matrix2d wY[3];
    double mu = 0;
};

struct Point {
    Eigen::Vector2d y;
    double t;
    Vec3 s;
};

bool strictlyInside(const Affine& a, const Point& p, double c[3], double d[3],
                    Eigen::Vector2d w[3]) {
    for (int j = 0; j < 3; ++j) {
        w[j] = a.w0[j] + a.wY[j] * p.y;
        c[j] = a.mu * (a.fn0[j] + a.fnY[j].dot(p.y)) - p.s[j] - p.t;
        d[j] = p.s[j] * p.s[j] - w[j].squaredNorm();
        if (!(c[j] > 0) || !(d[j] > 0) || !(p.s[j] > 0)) return false;
    }
    return true;
}

double barrier(const Affine& a, const Point& p, double weight) {
    double c[3], d[3];
    Eigen::Vector2d w[3];
    if (!strictlyInside(a, p, c, d, w)) return 1e300;
    double v = -weight * p.t;
    for (int j = 0; j < 3; ++j) v -= std::log(c[j]) + std::log(d[j]);
    return v;
}

Point moved(const Point& p, const Vec6& step, double scale) {
    return {p.y + scale * step.head<2>(), p.t + scale * step[2], p.s + scale * step.tail<3>()};
}

// One centring: Newton on weight * (-t) - sum log c_j - sum log d_j.
void centre(const Affine& a, Point& p, double weight) {
    for (int it = 0; it < 50; ++it) {
        double c[3], d[3];
        Eigen::Vector2d w[3];
        strictlyInside(a, p, c, d, w);
        Vec6 grad = Vec6::Zero();
        grad[2] = -weight;
        Mat6 hess = Mat6::Zero();
        for (int j = 0; j < 3; ++j) {
            Vec6 gc = Vec6::Zero(), gd = Vec6::Zero();
            gc.head<2>() = a.mu * a.fnY[j];
            gc[2] = -1;
            gc[3 + j] = -1;
            gd.head<2>() = -2 * a.wY[j].transpose() * w[j];
            gd[3 + j] = 2 * p.s[j];
            grad -= gc / c[j] + gd / d[j];
            hess += gc * gc.transpose() / (c[j] * c[j]) + gd * gd.transpose() / (d[j] * d[j]);
            hess.topLeftCorner<2, 2>() += 2 * a.wY[j].transpose() * a.wY[j] / d[j];
            hess(3 + j, 3 + j) -= 2 / d[j];
        }
        const Vec6 step = -hess.ldlt().solve(grad);
        const double decrement = -grad.dot(step);
        if (!(decrement > 1e-12)) return;
        const double v0 = barrier(a, p, weight);
        double scale = 1;
        while (scale > 1e-12 &&
               !(barrier(a, moved(p, step, scale), weight) <= v0 - 0.25 * scale * decrement))
            scale *= 0.5;
        if (scale <= 1e-12) return;
        p = moved(p, step, scale);
        if (decrement < 1e-10) return;
    }
}

}  // namespace

MaxMarginResult maxMarginBarrier(const PlaneGrasp& g) {
    MaxMarginResult r;
    Vec3 sum = Vec3::Zero();
    for (int j = 0; j < 3; ++j) sum += g.force[j].transpose() * g.inPlaneNormal[j];
    if (!(sum.norm() > 0) || !sum.allFinite()) {  // no internal force has a normal component
        r.margin = -1;
        r.worstContact = 1;
        return r;
    }
    const Vec3 axis = sum.normalized();
    const Vec3 helper = std::abs(axis.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY();
    Eigen::Matrix<double, 3, 2> z;
    z.col(0) = axis.cross(helper).normalized();
    z.col(1) = axis.cross(z.col(0));
    z /= sum.norm();
    const Vec3 origin = sum / sum.squaredNorm();
    Affine a;
    a.mu = g.mu;
    for (int j = 0; j < 3; ++j) {
        Eigen::Matrix2d l;  // |l f| = |f - (f.n) n| for an in-plane f
        const double len = g.inPlaneNormal[j].norm();
        const Vec2 along = len > 0 ? Vec2(g.inPlaneNormal[j] / len) : Vec2(1, 0);
        l.row(0) = g.tangentAxis[j].transpose();
        l.row(1) = g.outOfPlane[j] * along.transpose();
        a.fn0[j] = g.inPlaneNormal[j].dot(g.force[j] * origin);
        a.fnY[j] = (g.inPlaneNormal[j].transpose() * g.force[j] * z).transpose();
        a.w0[j] = l * g.force[j] * origin;
        a.wY[j] = l * g.force[j] * z;
    }
    Point p{Eigen::Vector2d::Zero(), 0, Vec3::Zero()};
    double lowest = 1e300;
    for (int j = 0; j < 3; ++j) {
        p.s[j] = a.w0[j].norm() + 1;
        lowest = std::min(lowest, a.mu * a.fn0[j] - p.s[j]);
    }
    p.t = lowest - 1;
    for (double weight = 1; weight < 1e15; weight *= 20) centre(a, p, weight);
    const Vec3 scaled = origin + z * p.y;
    r.lambda = scaled.cwiseQuotient(g.columns);
    r.margin = 1e300;
    for (int j = 0; j < 3; ++j) {
        r.margins[j] = a.mu * (a.fn0[j] + a.fnY[j].dot(p.y)) - (a.w0[j] + a.wY[j] * p.y).norm();
        r.margin = std::min(r.margin, r.margins[j]);
    }
    for (int j = 0; j < 3; ++j)
        if (r.margins[j] == r.margin) {
            r.worstContact = j + 1;
            break;
        }
    return r;
}

MaxMarginResult maxMargin(const Triple& positions, const Triple& normals, double muGrasp) {
    const PlaneGrasp g = planeGrasp(positions, normals, muGrasp);
    return maxMarginFast(g, feasiblePolygon(g));
}

}  // namespace trigrasp::grasp
