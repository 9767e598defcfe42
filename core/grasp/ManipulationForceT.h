// Exact interaction-free manipulation force (docs/algorithm.md section 3):
// fm_j = F/3 + (J^-1 M_c) x rho_j, with the contact centroid c, rho_j = r_j - c,
// J = sum(|rho|^2 I - rho rho^T), M_c = M - c x F. Equals W^T (W W^T)^-1 Fe.
// Written with the body vectors u = r3-r2, v = r1-r2, w = r1-r3 that the
// displacement stage already formed: sum rho rho^T = S/3 with the scatter
// S = u u^T + v v^T + w w^T and 3 rho = (v + w, -(u + v), u - w), so with
// J' = 3 J = tr(S) I - S and W' = J'^-1 M_c the factors of 3 cancel:
// fm_1 = F/3 + W' x (v + w), fm_2 = F/3 - W' x (u + v).
//
// J' is inverted in closed form from the plane of the contacts, not by its
// adjugate. With c = u x v (normal to the plane, where S has no part),
// J' c = tr(S) c, and in the plane J' is the adjugate of S's 2x2 block, whose
// determinant is |u x v|^2 + |u x w|^2 + |v x w|^2 = 3 |c|^2 (Cauchy-Binet;
// the three cross products are equal). So
//   J'^-1 = S / (3 |c|^2) + c c^T / (|c|^2 tr S),
// and S M_c = u (u.M_c) + v (v.M_c) + w (w.M_c) = (u - w)(u.M_c) + (v + w)(v.M_c)
// (w = v - u), with the sums the forces need anyway.
// The adjugate's determinant cancelled to about eps L^2 on a smallest
// eigenvalue of about h^2 (contact triangle of height h, longest edge L), so
// fm lost eps (L/h)^2 (4.4e-6 at 2 area/L^2 = 3e-6); |c| is exact to
// eps L/h, as an SVD of W is. 3 fewer multiplications, 7 fewer additions.
// tr S = |u|^2 + |v|^2 + |w|^2 comes from the displacement stage.
#pragma once

#include "grasp/FrameModel.h"

namespace trigrasp::grasp {

template <class S>
void manipulationForceT(const Tri<S>& tips, const Tri<S>& body, const S (&len2)[3],
                        const V3<S>& force, const V3<S>& moment, Tri<S>& fm) {
    const V3<S>& u = body[0];
    const V3<S>& v = body[1];
    const V3<S>& w = body[2];
    const S third = S(1.0 / 3.0);
    const V3<S> f3 = force * third;
    const V3<S> tipSum = tips[0] + tips[1] + tips[2];
    const V3<S> mc = moment - tipSum.cross(f3);  // c x F = (r1 + r2 + r3) x F/3
    const V3<S> n = u.cross(v);                  // 2 area times the unit normal
    const S n2 = n.squaredNorm();
    const S trace = len2[0] + len2[1] + len2[2];
    // Two reciprocals, not one of |c|^2 tr S: that is a sixth power of the
    // lengths, beyond the double range below about 1e-50 m. Neither depends
    // on the wrench.
    const S p = S(1) / (S(3) * n2), q = S(3) / trace;
    const V3<S> vw = v + w, uv = u + v;  // named, so that each sum is formed once
    // S M_c = u a + v b + w (b - a) = (u - w) a + (v + w) b, with u - w = (u + v) - (v + w)
    const V3<S> uw = uv - vw;
    // (c.M_c) / (|c|^2 tr S) as ((c.M_c) p) q: p q alone leaves the range too
    const S a = u.dot(mc) * p, b = v.dot(mc) * p, cn = (n.dot(mc) * p) * q;
    const V3<S> om = (uw * a + vw * b) + n * cn;  // W' = J'^-1 M_c
    const V3<S> x1 = om.cross(vw), x2 = om.cross(uv);
    fm[0] = f3 + x1;
    fm[1] = f3 - x2;
    fm[2] = (f3 + x2) - x1;  // 3 rho_3 = u - w = (u + v) - (v + w)
}

}  // namespace trigrasp::grasp
