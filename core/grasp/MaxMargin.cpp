// Convex feasibility test of docs/algorithm.md section 2: maximise the smallest
// grasp-cone margin over internal forces with sum_j fg_j.n_j = 1. The
// equality is eliminated (lambda = a/|a|^2 + Z y), leaving a concave
// maximisation in epigraph form over (y, t), solved by SLSQP.
//
// The answer is the best y SLSQP evaluated, judged by the true objective
// min_j margin_j(y), not NLopt's returned x: NLopt returns its best point
// among those meeting the constraint tolerance, and SLSQP approaches the
// active epigraph constraints t <= margin_j from outside by a few 1e-14
// (measured on the screwdriver grasp: 1.6e-14 .. 3.7e-14), so with a tight
// tolerance every iterate near the optimum counts as infeasible and NLopt
// handed back an early iterate (y = 0) with a negative margin. The min over
// j at any y is a valid lower bound of the optimum, so keeping the best one
// seen can never report a positive margin that does not exist.
#include <Eigen/Geometry>
#include <nlopt.hpp>

#include "grasp/InitialGraspSolver.h"

namespace trigrasp::grasp {
namespace {

struct MarginProblem {
    NullBasis basis = NullBasis::Zero();
    Triple normals{Vec3::Zero(), Vec3::Zero(), Vec3::Zero()};
    double mu = 0;
    Vec3 origin = Vec3::Zero();                                           // lambda at y = 0
    Eigen::Matrix<double, 3, 2> z = Eigen::Matrix<double, 3, 2>::Zero();  // lambda = origin + z y
    // Best point evaluated so far, by the unsmoothed min_j margin_j(y).
    Eigen::Vector2d bestY = Eigen::Vector2d::Zero();
    double bestMargin = -1e300;

    Vec3 lambdaAt(double y0, double y1) const { return origin + z * Eigen::Vector2d(y0, y1); }
};

// Smoothing of |f_t| at 0 (forces are of order 1 here): keeps SLSQP away
// from the kink without moving the optimum by more than 1e-12.
constexpr double kSmooth2 = 1e-24;

double margin(const MarginProblem& d, const Vec3& lambda, int j, Vec3* grad, bool smooth) {
    const Eigen::Matrix3d nj = d.basis.block<3, 3>(3 * j, 0);
    const Vec3 f = nj * lambda, n = d.normals[j];
    const double fn = f.dot(n);
    const Vec3 ft = f - fn * n;
    const double len = std::sqrt(ft.squaredNorm() + (smooth ? kSmooth2 : 0.0));
    if (grad)
        *grad =
            d.mu * nj.transpose() * n - (len > 0 ? Vec3(nj.transpose() * ft / len) : Vec3::Zero());
    return d.mu * fn - len;
}

double minMargin(const MarginProblem& d, const Vec3& lambda,
                 std::array<double, 3>* each = nullptr) {
    double worst = 1e300;
    for (int j = 0; j < 3; ++j) {
        const double m = margin(d, lambda, j, nullptr, false);
        if (each) (*each)[j] = m;
        worst = std::min(worst, m);
    }
    return worst;
}

double negT(unsigned, const double* x, double* g, void*) {
    if (g) {
        g[0] = 0;
        g[1] = 0;
        g[2] = -1;
    }
    return -x[2];
}

// t - margin_j(y) <= 0 for j = 1..3; records the best y by its true objective.
void tBelowMargins(unsigned, double* out, unsigned, const double* x, double* g, void* data) {
    auto& d = *static_cast<MarginProblem*>(data);
    const Vec3 lambda = d.lambdaAt(x[0], x[1]);
    if (!lambda.allFinite()) {
        for (int j = 0; j < 3; ++j) out[j] = 1e300;
        return;
    }
    for (int j = 0; j < 3; ++j) {
        Vec3 gl;
        out[j] = x[2] - margin(d, lambda, j, g ? &gl : nullptr, true);
        if (g) {
            const Eigen::Vector2d gy = d.z.transpose() * gl;
            g[3 * j] = -gy[0];
            g[3 * j + 1] = -gy[1];
            g[3 * j + 2] = 1;
        }
    }
    const double m = minMargin(d, lambda);
    if (m > d.bestMargin) {
        d.bestMargin = m;
        d.bestY = Eigen::Vector2d(x[0], x[1]);
    }
}

void runSlsqp(MarginProblem& d, const Eigen::Vector2d& y0) {
    nlopt::opt opt(nlopt::LD_SLSQP, 3);
    opt.set_min_objective(negT, nullptr);
    opt.add_inequality_mconstraint(tBelowMargins, &d, std::vector<double>(3, 1e-14));
    opt.set_lower_bounds({-1e4, -1e4, -1e4});
    opt.set_upper_bounds({1e4, 1e4, 1.0});
    opt.set_xtol_rel(1e-13);
    opt.set_maxeval(2000);
    std::vector<double> x{y0[0], y0[1], minMargin(d, d.lambdaAt(y0[0], y0[1])) - 1};
    double value = 0;
    try {
        opt.optimize(x, value);
    } catch (const std::exception&) {
        // roundoff-limited or stopped early: the best evaluated point is kept in d
    }
    const double m = minMargin(d, d.lambdaAt(x[0], x[1]));
    if (m > d.bestMargin) {
        d.bestMargin = m;
        d.bestY = Eigen::Vector2d(x[0], x[1]);
    }
}

}  // namespace

MaxMarginResult maxMarginNlopt(const Triple& positions, const Triple& normals, double muGrasp) {
    MaxMarginResult r;
    MarginProblem d;
    d.basis = nullBasis(positions);
    d.normals = normals;
    d.mu = muGrasp;
    Vec3 a = Vec3::Zero();
    for (int j = 0; j < 3; ++j) a += d.basis.block<3, 3>(3 * j, 0).transpose() * normals[j];
    if (!(a.norm() > 0) || !a.allFinite()) {  // no internal force has a normal component
        r.margin = -1;
        r.worstContact = 1;
        return r;
    }
    const Vec3 axis = a.normalized();
    const Vec3 helper = std::abs(axis.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY();
    const Vec3 z1 = axis.cross(helper).normalized(), z2 = axis.cross(z1);
    const double scale = 1.0 / a.norm();  // lambda per unit y, so y is dimensionless
    d.origin = a / a.squaredNorm();
    d.z.col(0) = z1 * scale;
    d.z.col(1) = z2 * scale;
    d.bestMargin = minMargin(d, d.origin);
    runSlsqp(d, Eigen::Vector2d::Zero());
    // A non-positive answer declares the grasp infeasible: confirm it with a
    // second run from the best point (a concave problem has no other optimum,
    // so this only guards against an early stop of the first run).
    if (!(d.bestMargin > 0)) runSlsqp(d, d.bestY);
    r.lambda = d.lambdaAt(d.bestY[0], d.bestY[1]);
    r.margin = minMargin(d, r.lambda, &r.margins);
    for (int j = 0; j < 3; ++j)
        if (r.margins[j] == r.margin) {
            r.worstContact = j + 1;
            break;
        }
    return r;
}

}  // namespace trigrasp::grasp
