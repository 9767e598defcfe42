// Object displacement from the fingertips (docs/algorithm.md section 4).
// Every screw formula is evaluated in homogeneous (quaternion) form: the
// Rodrigues vector b = x / w is never formed, so half turns (w = 0) need no
// special case. The formula is chosen by dimensionless conditioning tests
// and, for the in-plane formulas, by a round-off-level test that the axis
// lies in the contact plane; the orthonormal-triad fit is the fallback. The
// current body vectors u, v, w are kept for the force stages, which need the
// same fingertip differences. See docs/algorithm.md.
#pragma once

#include "grasp/FrameModel.h"
#include "grasp/GraspTypes.h"

namespace trigrasp::grasp {

/// max(|x|, |y|, |z|)
template <class S>
S maxAbs(const V3<S>& a) {
    using std::abs;
    S r = abs(a.x());
    const S y = abs(a.y()), z = abs(a.z());
    if (y > r) r = y;
    if (z > r) r = z;
    return r;
}

template <class S>
struct DisplacementT {
    DisplacementCase kind = DisplacementCase::Translation;
    Tri<S> body{};          ///< current u = r-q, v = p-q, w = p-r (shared with the force stages)
    S len2[3] = {0, 0, 0};  ///< |u|^2, |v|^2, |w|^2 (rigidity test and residual)
    M3<S> rotation = M3<S>::Identity();
    S qw = 1;  ///< quaternion (qw, qv), unnormalised; qw >= 0 after rotationAxisT
    V3<S> qv = V3<S>::Zero();
    S qn2 = 0;    ///< |qv|^2
    S qnorm = 0;  ///< |qv|, set by rotationAxisT (display)
    bool hasAxis = false;
    V3<S> axis = V3<S>::Zero();
    S angle = 0;
};

/// R = I + 2 (w [x]x + [x]x^2) / (w^2 + |x|^2) from the homogeneous pair,
/// with k = w^2 + |x|^2 and n2 = |x|^2 already computed by the case test.
/// (w, x) and (-w, -x) give the same R, so no sign fix is needed here.
/// With a = (2/k) x: R = I + w [a]x + [a]x [x]x, i.e. 12 products.
template <class S>
void rotationFromQuaternion(S w, const V3<S>& x, S k, S n2, DisplacementT<S>& d) {
    const S f = S(2) / k;
    const S ax = f * x.x(), ay = f * x.y(), az = f * x.z();
    const S xx = ax * x.x(), yy = ay * x.y(), zz = az * x.z();
    const S xy = ax * x.y(), xz = ax * x.z(), yz = ay * x.z();
    const S wx = w * ax, wy = w * ay, wz = w * az;
    M3<S>& r = d.rotation;
    r(0, 0) = S(1) - (yy + zz);
    r(1, 1) = S(1) - (xx + zz);
    r(2, 2) = S(1) - (xx + yy);
    r(0, 1) = xy - wz;
    r(1, 0) = xy + wz;
    r(0, 2) = xz + wy;
    r(2, 0) = xz - wy;
    r(1, 2) = yz - wx;
    r(2, 1) = yz + wx;
    d.qw = w;
    d.qv = x;
    d.qn2 = n2;
}

/// Unit axis x/|x| of the quaternion cases, with w made >= 0 (display only:
/// R does not need it). The angle 2 atan2(|x|, w) is the fourth lane of the
/// frame's atan2 (diagnosticsT). The triad fit and the translation case set
/// their own axis and angle.
template <class S>
void rotationAxisT(DisplacementT<S>& d) {
    if (d.kind == DisplacementCase::Translation || d.kind == DisplacementCase::Triad) return;
    if (d.qw < S(0)) {
        d.qw = -d.qw;
        d.qv = -d.qv;
    }
    d.qnorm = sqrt(d.qn2);
    d.hasAxis = d.qnorm > S(0);
    if (d.hasAxis)
        d.axis = d.qv * (S(1) / d.qnorm);
    else
        d.kind = DisplacementCase::Translation;  // (w, 0): R = I exactly, a motion at round-off
}

/// Special cases 2 and 3 (eqs 30-35) in homogeneous form: (n.sv, n x dv)
/// from v, or, when v is ill-conditioned (axis along v = p - q), the same
/// from w = p - r. As n is normal to v0, n.sv = n.dv and so
/// |n x dv|^2 + (n.sv)^2 = |n|^2 |dv|^2 (Lagrange): v is judged by |dv|^2
/// against |du|^2 + |dv|^2, and the pair is then never smaller than
/// delta |n| |dd| (for w, |dw| >= |du| - |dv| > (1 - 2 delta) |dd|).
/// But n x dv is of second order in the angle (dv's first-order part is
/// along n), so round-off of the coordinates, eps |q| in dv, puts an error
/// of about eps |q| / (|v| phi) into R: the candidate is refused (false,
/// and the triad fit is used) below sin(phi/2) = 1e-2, where that error
/// stays within ~1e2 eps |q| / |v|. Called only once the caller has shown
/// the axis to lie in the plane to round-off (the formulas are exact only
/// then).
template <class S>
bool inPlaneCandidate(const FrameModelT<S>& m, const V3<S>& dv, const V3<S>& sv, S dv2, S dd2,
                      DisplacementT<S>& d) {
    V3<S> nc;
    S dc;
    if (dv2 >= m.edgeSelect * dd2) {
        nc = m.plane0.cross(dv);
        dc = m.plane0.dot(sv);
        d.kind = DisplacementCase::AxisInPlane;
    } else {
        const V3<S> dw = d.body[2] - m.w0, sw = d.body[2] + m.w0;
        nc = m.plane0.cross(dw);
        dc = m.plane0.dot(sw);
        d.kind = DisplacementCase::AxisAlongEdge;
    }
    const S nc2 = nc.squaredNorm();
    const S kc = nc2 + dc * dc;  // nc2 / kc = sin^2(phi / 2)
    if (!(nc2 >= m.inPlaneMinSin2 * kc)) return false;
    rotationFromQuaternion(dc, nc, kc, nc2, d);
    return true;
}

/// Robust fallback: R = T_now T_initial^T from orthonormal triads.
template <class S>
void triadFit(const FrameModelT<S>& m, DisplacementT<S>& d) {
    const V3<S>& u2 = d.body[0];
    const V3<S>& v2 = d.body[1];
    const V3<S> e1 = v2 * (S(1) / v2.norm());
    const V3<S> n = v2.cross(u2);
    const V3<S> e3 = n * (S(1) / n.norm());
    const V3<S> e2 = e3.cross(e1);
    M3<S> t;
    t.col(0) = e1;
    t.col(1) = e2;
    t.col(2) = e3;
    d.kind = DisplacementCase::Triad;
    d.rotation = t * m.triad0.transpose();
    // Axis and angle from R, well conditioned near half turns too.
    const M3<S>& r = d.rotation;
    const V3<S> om(r(2, 1) - r(1, 2), r(0, 2) - r(2, 0), r(1, 0) - r(0, 1));  // 2 sin(phi) s
    const S cm1 = r(0, 0) + r(1, 1) + r(2, 2) - S(1);                         // 2 cos(phi)
    const S sn = om.norm();
    d.angle = atan2(sn, cm1);
    V3<S> s = om;
    if (cm1 < S(0)) {  // near a half turn: the largest column of R + R^T - 2cos(phi) I
        const M3<S> b = r + r.transpose() - cm1 * M3<S>::Identity();
        int best = 0;
        for (int i = 1; i < 3; ++i)
            if (b(i, i) > b(best, best)) best = i;
        s = b.col(best);
        if (s.dot(om) < S(0)) s = -s;
    }
    const S sn2 = s.norm();
    d.hasAxis = sn2 > S(0);
    if (d.hasAxis) d.axis = s * (S(1) / sn2);
    d.qw = cos(d.angle / S(2));
    d.qnorm = sin(d.angle / S(2));
    d.qv = d.axis * d.qnorm;
    d.qn2 = d.qnorm * d.qnorm;
}

/// For a rigid motion the homogeneous eq 26 pair (du.sv, du x dv) is
/// (b.(su x sv)) (1, b), and k = |du x dv|^2 + (du.sv)^2 satisfies
/// k / dd2 = 4 (s.P)^2 / (|u_perp|^2 + |v_perp|^2) for any angle, with
/// P = v0 x u0 and u_perp, v_perp the parts of u0, v0 normal to the axis s:
/// a dimensionless measure of how far the axis leaves the contact plane.
/// Above generalCond eq 26 is well conditioned; at or below planeTol the
/// axis lies in the plane to round-off and the in-plane formulas are exact;
/// in between the triad fit is used.
///
/// All of that holds for a rigid motion only. Measured fingertips are not
/// rigid, and the screw formulas turn a small non-rigidity into a large
/// error in R: a 5e-11 m nudge of one fingertip of a still object made the
/// in-plane formula report a half turn. So the screw formulas are used only
/// when the three squared edge lengths are unchanged to round-off of the
/// initial coordinates (rigidTol); other data take the triad fit, whose
/// error is of the order of the data's own. (Far from where it started, the
/// round-off of the coordinates grows, and exact data may take the triad fit
/// too: still correct, with the case reported.)
template <class S>
void displacementT(const FrameModelT<S>& m, const Tri<S>& tips, DisplacementT<S>& d) {
    using std::abs;
    d.body[0] = tips[2] - tips[1];
    d.body[1] = tips[0] - tips[1];
    d.body[2] = tips[0] - tips[2];
    for (int i = 0; i < 3; ++i) d.len2[i] = d.body[i].squaredNorm();
    const V3<S>& u2 = d.body[0];
    const V3<S>& v2 = d.body[1];
    const V3<S> du = u2 - m.u0, dv = v2 - m.v0;
    const S dv2 = dv.squaredNorm();
    const S dd2 = du.squaredNorm() + dv2;
    // Round-off of the coordinates scales with their largest magnitude.
    const S q = maxAbs(tips[1]);
    if (dd2 <= m.translationTol2Base + m.translationTol2Factor * (q * q)) {
        d.kind = DisplacementCase::Translation;  // eq 29: body vectors unchanged to round-off
        d.rotation.setIdentity();
        d.qw = 1;
        d.qv.setZero();
        d.qn2 = 0;
        d.angle = 0;
        d.hasAxis = false;
        return;
    }
    S stretch = abs(d.len2[0] - m.edge0Sq[0]);
    const S s1 = abs(d.len2[1] - m.edge0Sq[1]), s2 = abs(d.len2[2] - m.edge0Sq[2]);
    if (s1 > stretch) stretch = s1;
    if (s2 > stretch) stretch = s2;
    if (!(stretch <= m.rigidTol)) {
        triadFit(m, d);  // not rigid to round-off (or not finite)
        return;
    }
    const V3<S> sv = v2 + m.v0;
    const V3<S> nb = du.cross(dv);  // eq 26 numerator
    const S den = du.dot(sv);       // eq 26 denominator
    const S nb2 = nb.squaredNorm();
    const S k = nb2 + den * den;
    if (k >= m.generalCond * dd2) {
        d.kind = DisplacementCase::General;
        rotationFromQuaternion(den, nb, k, nb2, d);
        return;
    }
    if (k <= m.planeTol * dd2 && dd2 >= m.inPlaneMinMotion2 &&
        inPlaneCandidate(m, dv, sv, dv2, dd2, d))
        return;
    triadFit(m, d);
}

}  // namespace trigrasp::grasp
