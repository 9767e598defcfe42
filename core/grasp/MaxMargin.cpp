// Convex feasibility test of ALGORITHM.md section 2: maximise the smallest
// grasp-cone margin over internal forces with sum_j fg_j.n_j = 1. The
// equality is eliminated (lambda = a/|a|^2 + Z y), leaving a concave
// maximisation in epigraph form over (y, t), solved by SLSQP.
#include "grasp/InitialGraspSolver.h"

#include <Eigen/Geometry>
#include <nlopt.hpp>

namespace trigrasp::grasp {
namespace {

struct MarginData {
    NullBasis basis;
    Triple normals;
    double mu = 0;
    Vec3 origin;                        // lambda at y = 0
    Eigen::Matrix<double, 3, 2> z;      // lambda = origin + z y
    int j = 0;                          // contact of this constraint
};

// Smoothing of |f_t| at 0 (forces are of order 1 here): keeps SLSQP away
// from the kink without moving the optimum by more than 1e-12.
constexpr double kSmooth2 = 1e-24;

double margin(const MarginData& d, const Vec3& lambda, int j, Vec3* grad, bool smooth) {
    const Eigen::Matrix3d nj = d.basis.block<3, 3>(3 * j, 0);
    const Vec3 f = nj * lambda, n = d.normals[j];
    const double fn = f.dot(n);
    const Vec3 ft = f - fn * n;
    const double len = std::sqrt(ft.squaredNorm() + (smooth ? kSmooth2 : 0.0));
    if (grad) *grad = d.mu * nj.transpose() * n - (len > 0 ? Vec3(nj.transpose() * ft / len) : Vec3::Zero());
    return d.mu * fn - len;
}

double negT(unsigned, const double* x, double* g, void*) {
    if (g) { g[0] = 0; g[1] = 0; g[2] = -1; }
    return -x[2];
}

double tBelowMargin(unsigned, const double* x, double* g, void* data) {
    const auto& d = *static_cast<const MarginData*>(data);
    const Vec3 lambda = d.origin + d.z * Eigen::Vector2d(x[0], x[1]);
    Vec3 gl;
    const double m = margin(d, lambda, d.j, &gl, true);
    if (g) {
        const Eigen::Vector2d gy = d.z.transpose() * gl;
        g[0] = -gy[0]; g[1] = -gy[1]; g[2] = 1;
    }
    return x[2] - m;
}

}  // namespace

MaxMarginResult maxMargin(const Triple& positions, const Triple& normals, double muGrasp) {
    MaxMarginResult r;
    const NullBasis basis = nullBasis(positions);
    Vec3 a = Vec3::Zero();
    for (int j = 0; j < 3; ++j) a += basis.block<3, 3>(3 * j, 0).transpose() * normals[j];
    std::array<MarginData, 3> data;
    const Vec3 axis = a.normalized();
    const Vec3 helper = std::abs(axis.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY();
    const Vec3 z1 = axis.cross(helper).normalized(), z2 = axis.cross(z1);
    const double scale = 1.0 / a.norm();  // lambda per unit y, so y is dimensionless
    for (int j = 0; j < 3; ++j) {
        data[j] = {basis, normals, muGrasp, a / a.squaredNorm(), Eigen::Matrix<double, 3, 2>(), j};
        data[j].z << z1 * scale, z2 * scale;
    }
    if (!(a.norm() > 0) || !a.allFinite()) {  // no internal force has a normal component
        r.margin = -1;
        r.worstContact = 1;
        return r;
    }
    nlopt::opt opt(nlopt::LD_SLSQP, 3);
    opt.set_min_objective(negT, nullptr);
    for (auto& d : data) opt.add_inequality_constraint(tBelowMargin, &d, 1e-14);
    opt.set_lower_bounds({-1e4, -1e4, -1e4});
    opt.set_upper_bounds({1e4, 1e4, 1.0});
    opt.set_xtol_rel(1e-13);
    opt.set_maxeval(2000);
    std::vector<double> x{0, 0, 0};
    double worst = 1e300;
    for (int j = 0; j < 3; ++j) worst = std::min(worst, margin(data[0], data[0].origin, j, nullptr, false));
    x[2] = worst - 1;
    double value = 0;
    try {
        opt.optimize(x, value);
    } catch (const std::exception&) {
        // roundoff-limited or stopped early: x holds the best point found
    }
    r.lambda = data[0].origin + data[0].z * Eigen::Vector2d(x[0], x[1]);
    r.margin = 1e300;
    for (int j = 0; j < 3; ++j) {
        r.margins[j] = margin(data[0], r.lambda, j, nullptr, false);
        if (r.margins[j] < r.margin) { r.margin = r.margins[j]; r.worstContact = j + 1; }
    }
    return r;
}

}  // namespace trigrasp::grasp
