// Implementation of the paper's reduced manipulation-force scheme (template).
#pragma once

#include <Eigen/Geometry>

#include "grasp/PaperVariants.h"

namespace trigrasp::grasp {

template <class S>
Eigen::Matrix<S, 2, 2> inverse2(const Eigen::Matrix<S, 2, 2>& a) {
    const S inv = S(1) / (a(0, 0) * a(1, 1) - a(0, 1) * a(1, 0));
    Eigen::Matrix<S, 2, 2> r;
    r << a(1, 1) * inv, -a(0, 1) * inv, -a(1, 0) * inv, a(0, 0) * inv;
    return r;
}

/// Appendix A: inverse of the symmetric 4x4 G G^T by 2x2 partition.
template <class S>
Eigen::Matrix<S, 4, 4> partitionInverse(const Eigen::Matrix<S, 4, 4>& g) {
    using M2 = Eigen::Matrix<S, 2, 2>;
    const M2 p = g.template block<2, 2>(0, 0), q = g.template block<2, 2>(0, 2),
             r = g.template block<2, 2>(2, 2);
    Eigen::Matrix<S, 4, 4> out;
    const S detR = r(0, 0) * r(1, 1) - r(0, 1) * r(1, 0);
    if (abs(detR) > S(0)) {  // eq A1
        const M2 ri = inverse2(r);
        const M2 x = inverse2(M2(p - q * ri * q.transpose()));
        const M2 xqri = x * q * ri;
        out.template block<2, 2>(0, 0) = x;
        out.template block<2, 2>(0, 2) = -xqri;
        out.template block<2, 2>(2, 0) = -xqri.transpose();
        out.template block<2, 2>(2, 2) = ri + ri * q.transpose() * xqri;
    } else {  // eq A2
        const M2 pi = inverse2(p);
        const M2 y = inverse2(M2(r - q.transpose() * pi * q));
        const M2 piqy = pi * q * y;
        out.template block<2, 2>(0, 0) = pi + piqy * q.transpose() * pi;
        out.template block<2, 2>(0, 2) = -piqy;
        out.template block<2, 2>(2, 0) = -piqy.transpose();
        out.template block<2, 2>(2, 2) = y;
    }
    return out;
}

template <class S>
void paperReducedManipulationT(const Tri<S>& tips, const V3<S>& force, const V3<S>& moment,
                               Tri<S>& fm) {
    const V3<S> e2 = tips[1] - tips[0], e3 = tips[2] - tips[0];
    const V3<S> mn = moment - tips[0].cross(force);  // eq 21
    const S fn = force.dot(e2 + e3) * S(1.0 / 3.0);  // eq 22, with the 1/3
    Eigen::Matrix<S, 4, 6> g;                        // eq 23
    g << S(0), -e2.z(), e2.y(), S(0), -e3.z(), e3.y(), e2.z(), S(0), -e2.x(), e3.z(), S(0), -e3.x(),
        -e2.y(), e2.x(), S(0), -e3.y(), e3.x(), S(0), e2.x(), e2.y(), e2.z(), e3.x(), e3.y(),
        e3.z();
    const Eigen::Matrix<S, 4, 4> ggt = g * g.transpose();
    Eigen::Matrix<S, 4, 1> rhs;
    rhs << mn, fn;
    const Eigen::Matrix<S, 6, 1> x = g.transpose() * (partitionInverse(ggt) * rhs);  // eq 24
    fm[1] = x.template head<3>();
    fm[2] = x.template tail<3>();
    fm[0] = force - fm[1] - fm[2];  // eq 16
}

}  // namespace trigrasp::grasp
