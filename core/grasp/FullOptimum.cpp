#include "grasp/FullOptimum.h"

#include <nlopt.hpp>

#include "grasp/GraspModel.h"

namespace trigrasp::grasp {
namespace {

struct Data {
    NullBasis basis;
    Triple fm, n;
    double m = 0, scale2 = 1;
    int evaluations = 0;
};

double objective(unsigned, const double* x, double* g, void* p) {
    auto& d = *static_cast<Data*>(p);
    ++d.evaluations;
    const Vec3 l(x[0], x[1], x[2]);
    const Eigen::Matrix3d gram = d.basis.transpose() * d.basis;
    if (g)
        for (int i = 0; i < 3; ++i) g[i] = 2 * (gram * l)[i] / d.scale2;
    return l.dot(gram * l) / d.scale2;
}

// Per finger (scaled by the force scale): |f| - sqrt(m) (f.n) <= 0, i.e.
// |f_t| <= mu (f.n) with f.n >= 0, written as a norm minus a linear term so
// that each constraint is convex (the squared form |f|^2 - m (f.n)^2 is not:
// its zero set is the double cone, and SLSQP's linearisations of it can lead
// an infeasible start astray). |f| is smoothed by a 1e-12 relative floor.
void cones(unsigned, double* out, unsigned, const double* x, double* g, void* p) {
    const auto& d = *static_cast<const Data*>(p);
    const Vec3 l(x[0], x[1], x[2]);
    const double s = std::sqrt(d.scale2), sm = std::sqrt(d.m);
    for (int j = 0; j < 3; ++j) {
        const Eigen::Matrix3d nj = d.basis.block<3, 3>(3 * j, 0);
        const Vec3 f = d.fm[j] + nj * l;
        const double norm = std::sqrt(f.squaredNorm() + 1e-24 * d.scale2);
        out[j] = (norm - sm * f.dot(d.n[j])) / s;
        if (!g) continue;
        const Vec3 gc = nj.transpose() * (f / norm - sm * d.n[j]) / s;
        for (int k = 0; k < 3; ++k) g[3 * j + k] = gc[k];
    }
}

bool inCones(const Data& d, const Vec3& l) {
    double c[3];
    cones(3, c, 3, l.data(), nullptr, const_cast<Data*>(&d));
    for (double v : c)
        if (!(v <= 1e-9)) return false;  // relative to the force scale
    return true;
}

}  // namespace

FullOptimumResult fullOptimum(const Triple& tips, const Triple& fm, const Triple& normals,
                              double mu, const Vec3& lambdaStart) {
    Data d{nullBasis(tips), fm, normals, 1 + mu * mu, 1, 0};
    double scale = 0;
    const Triple start = internalForces(d.basis, lambdaStart);
    for (int j = 0; j < 3; ++j) scale = std::max(scale, (fm[j] + start[j]).norm());
    d.scale2 = scale > 0 ? scale * scale : 1;
    nlopt::opt opt(nlopt::LD_SLSQP, 3);
    opt.set_min_objective(objective, &d);
    opt.add_inequality_mconstraint(cones, &d, std::vector<double>(3, 1e-12));
    opt.set_xtol_rel(1e-10);
    opt.set_maxeval(400);
    std::vector<double> x{lambdaStart.x(), lambdaStart.y(), lambdaStart.z()};
    double value = 0;
    try {
        opt.optimize(x, value);
    } catch (const std::exception&) {
        // round-off limited: x is the last iterate, checked below
    }
    FullOptimumResult r;
    Vec3 l(x[0], x[1], x[2]);
    r.converged = l.allFinite() && inCones(d, l);
    if (!r.converged) l = lambdaStart;
    r.lambda = l;
    r.internalForce = internalForces(d.basis, l);
    for (int j = 0; j < 3; ++j) r.finalForce[j] = fm[j] + r.internalForce[j];
    r.internalNorm = (d.basis * l).norm();
    r.startInternalNorm = (d.basis * lambdaStart).norm();
    r.evaluations = d.evaluations;
    return r;
}

}  // namespace trigrasp::grasp
