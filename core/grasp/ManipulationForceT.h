// Exact interaction-free manipulation force (ALGORITHM.md section 3):
// fm_j = F/3 + (J^-1 M_c) x rho_j, with the contact centroid c, rho_j = r_j - c,
// J = sum(|rho|^2 I - rho rho^T), M_c = M - c x F. Equals W^T (W W^T)^-1 Fe.
// Written with the body vectors u = r3-r2, v = r1-r2, w = r1-r3 that the
// displacement stage already formed: sum rho rho^T = (u u^T + v v^T + w w^T)/3
// and 3 rho = (v + w, -(u + v), u - w), so with J' = 3 J and W' = J'^-1 M_c
// the factors of 3 cancel: fm_1 = F/3 + W' x (v + w), fm_2 = F/3 - W' x (u + v).
// The component squares of u, v, w come from the displacement stage, which
// needs them for its rigidity test.
#pragma once

#include "grasp/FrameModel.h"

namespace trigrasp::grasp {

template <class S>
void manipulationForceT(const Tri<S>& tips, const Tri<S>& body, const Tri<S>& sq, const V3<S>& force, const V3<S>& moment,
                        Tri<S>& fm) {
    const V3<S>& u = body[0];
    const V3<S>& v = body[1];
    const V3<S>& w = body[2];
    // Scatter u u^T + v v^T + w w^T; J' = trace I - scatter, written without negations.
    S sxx = sq[0].x() + sq[1].x() + sq[2].x();
    S syy = sq[0].y() + sq[1].y() + sq[2].y();
    S szz = sq[0].z() + sq[1].z() + sq[2].z();
    S sxy = u.x() * u.y() + v.x() * v.y() + w.x() * w.y();
    S sxz = u.x() * u.z() + v.x() * v.z() + w.x() * w.z();
    S syz = u.y() * u.z() + v.y() * v.z() + w.y() * w.z();
    S jxx = syy + szz, jyy = sxx + szz, jzz = sxx + syy;  // off-diagonals are -sxy, -sxz, -syz
    // Adjugate of J' (symmetric), signs folded in.
    S axx = jyy * jzz - syz * syz, ayy = jxx * jzz - sxz * sxz, azz = jxx * jyy - sxy * sxy;
    S axy = sxy * jzz + sxz * syz, axz = sxz * jyy + sxy * syz, ayz = syz * jxx + sxy * sxz;
    S det = jxx * axx - sxy * axy - sxz * axz;
    const S third = S(1.0 / 3.0);
    const V3<S> f3 = force * third;
    const V3<S> tipSum = tips[0] + tips[1] + tips[2];
    const V3<S> mc = moment - tipSum.cross(f3);  // c x F = (r1 + r2 + r3) x F/3
    const S inv = S(1) / det;
    const V3<S> om((axx * mc.x() + axy * mc.y() + axz * mc.z()) * inv,
                   (axy * mc.x() + ayy * mc.y() + ayz * mc.z()) * inv,
                   (axz * mc.x() + ayz * mc.y() + azz * mc.z()) * inv);
    const V3<S> vw = v + w, uv = u + v;  // named, so that each sum is formed once
    const V3<S> x1 = om.cross(vw), x2 = om.cross(uv);
    fm[0] = f3 + x1;
    fm[1] = f3 - x2;
    fm[2] = (f3 + x2) - x1;  // 3 rho_3 = u - w = (u + v) - (v + w)
}

}  // namespace trigrasp::grasp
