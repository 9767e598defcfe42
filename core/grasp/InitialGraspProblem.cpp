#include <cmath>

#include "grasp/InitialGraspSolver.h"

namespace trigrasp::grasp {
namespace {

Eigen::Matrix3d block(const NullBasis& n, int j) { return n.block<3, 3>(3 * j, 0); }

}  // namespace

double InitialGraspProblem::objective(const Vec3& lambda, Vec3* grad) const {
    const Triple f = internalForces(basis, lambda);
    double len[3];
    Vec3 g[3];
    for (int j = 0; j < 3; ++j) {
        len[j] = f[j].norm();
        g[j] = len[j] > 0 ? Vec3(block(basis, j).transpose() * f[j] / len[j]) : Vec3::Zero();
    }
    const double d2 = len[0] - len[1], d3 = len[0] - len[2];
    if (grad) *grad = 2 * d2 * (g[0] - g[1]) + 2 * d3 * (g[0] - g[2]);
    return d2 * d2 + d3 * d3;
}

void InitialGraspProblem::constraints(const Vec3& lambda, double out[7],
                                      Eigen::Matrix<double, 7, 3>* grad) const {
    const Triple f = internalForces(basis, lambda);
    for (int j = 0; j < 3; ++j) {
        const Eigen::Matrix3d nj = block(basis, j);
        const double fn = f[j].dot(normals[j]), len = f[j].norm(), root = std::sqrt(coneM);
        // The cone in its convex norm form, |f| <= sqrt(1 + mu_g^2) f.n. The
        // squared form |f|^2 - m (f.n)^2 is zero on the double cone and
        // flat at f = 0, and SLSQP stalled on it (1 grasp in 170).
        out[j] = len - root * fn;
        out[3 + j] = -fn;
        if (grad) {
            const Vec3 unit = len > 0 ? Vec3(f[j] / len) : Vec3::Zero();
            grad->row(j) = (nj.transpose() * (unit - root * normals[j])).transpose();
            grad->row(3 + j) = -(nj.transpose() * normals[j]).transpose();
        }
    }
    const Eigen::Matrix3d g = basis.transpose() * basis;
    out[6] = lambda.dot(g * lambda) - 1;
    if (grad) grad->row(6) = (2 * g * lambda).transpose();
}

}  // namespace trigrasp::grasp
