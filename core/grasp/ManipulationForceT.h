// Exact interaction-free manipulation force (ALGORITHM.md section 3):
// fm_j = F/3 + (J^-1 M_c) x rho_j, with the contact centroid c, rho_j = r_j - c,
// J = sum(|rho|^2 I - rho rho^T), M_c = M - c x F. Equals W^T (W W^T)^-1 Fe.
#pragma once

#include "grasp/FrameModel.h"

namespace trigrasp::grasp {

template <class S>
void manipulationForceT(const Tri<S>& tips, const V3<S>& force, const V3<S>& moment, Tri<S>& fm) {
    const S third = S(1.0 / 3.0);
    const V3<S> c = (tips[0] + tips[1] + tips[2]) * third;
    const V3<S> p1 = tips[0] - c, p2 = tips[1] - c, p3 = tips[2] - c;
    // Scatter sum rho rho^T; J = trace(S) I - S, written without negations.
    S sxx = p1.x() * p1.x() + p2.x() * p2.x() + p3.x() * p3.x();
    S syy = p1.y() * p1.y() + p2.y() * p2.y() + p3.y() * p3.y();
    S szz = p1.z() * p1.z() + p2.z() * p2.z() + p3.z() * p3.z();
    S sxy = p1.x() * p1.y() + p2.x() * p2.y() + p3.x() * p3.y();
    S sxz = p1.x() * p1.z() + p2.x() * p2.z() + p3.x() * p3.z();
    S syz = p1.y() * p1.z() + p2.y() * p2.z() + p3.y() * p3.z();
    S jxx = syy + szz, jyy = sxx + szz, jzz = sxx + syy;  // off-diagonals are -sxy, -sxz, -syz
    // Adjugate of J (symmetric), signs folded in.
    S axx = jyy * jzz - syz * syz, ayy = jxx * jzz - sxz * sxz, azz = jxx * jyy - sxy * sxy;
    S axy = sxy * jzz + sxz * syz, axz = sxz * jyy + sxy * syz, ayz = syz * jxx + sxy * sxz;
    S det = jxx * axx - sxy * axy - sxz * axz;
    const V3<S> mc = moment - c.cross(force);
    const S inv = S(1) / det;
    const V3<S> w((axx * mc.x() + axy * mc.y() + axz * mc.z()) * inv,
                  (axy * mc.x() + ayy * mc.y() + ayz * mc.z()) * inv,
                  (axz * mc.x() + ayz * mc.y() + azz * mc.z()) * inv);
    const V3<S> f3 = force * third;
    const V3<S> x1 = w.cross(p1), x2 = w.cross(p2);
    fm[0] = f3 + x1;
    fm[1] = f3 + x2;
    fm[2] = f3 - x1 - x2;  // rho_3 = -(rho_1 + rho_2)
}

}  // namespace trigrasp::grasp
