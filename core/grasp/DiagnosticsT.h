// Display diagnostics of one frame: the cone margins of the final forces
// against the safety cone (newtons and degrees) and the rotation angle of the
// quaternion cases. Their four atan2 are one fastAtan2x4 (two SSE2 registers
// for double). Not needed for the forces.
#pragma once

#include "grasp/DisplacementT.h"
#include "grasp/FastAtan.h"
#include "grasp/FrameModel.h"

namespace trigrasp::grasp {

/// Margins of the final forces ff_j = fm_j + k fg_j, taken from their parts:
/// fn = fm.n + k fg.n and the tangential force ft = |fm x n + k fg x n|. The
/// cross product keeps ft exact to round-off of the force scale when the force
/// is nearly normal, where sqrt(|ff|^2 - fn^2) loses half the digits (a
/// tangential 1e-9 of the normal force vanishes in |ff|^2); the parts can be
/// formed before k is known, which leaves 2 operations per component after it.
/// Needs rotationAxisT(d) first (w >= 0 and |x|); sets d.angle in the
/// quaternion cases.
template <class S>
void diagnosticsT(const FrameModelT<S>& m, const Tri<S>& fm, const Tri<S>& fg, S k, const Tri<S>& n,
                  DisplacementT<S>& d, S marginN[3], S marginDeg[3]) {
    const S degPerRad = S(57.295779513082320876798154814105);
    const Lanes3<S> f[3] = {component(fm, 0), component(fm, 1), component(fm, 2)};
    const Lanes3<S> g[3] = {component(fg, 0), component(fg, 1), component(fg, 2)};
    const Lanes3<S> nn[3] = {component(n, 0), component(n, 1), component(n, 2)};
    const Lanes3<S> fn = dots(f, nn) + k * dots(g, nn);
    Lanes3<S> t[3];
    for (int i = 0; i < 3; ++i) {
        const int a = (i + 1) % 3, b = (i + 2) % 3;
        t[i] = (f[a] * nn[b] - f[b] * nn[a]) + k * (g[a] * nn[b] - g[b] * nn[a]);  // (ff x n)_i
    }
    const Lanes3<S> ft = dots(t, t).sqrt();
    const Lanes3<S> mn = m.coneMu * fn - ft;
    // atan(mu) - angle(f, n) = arg((1 + i mu)(fn - i ft))
    const Lanes3<S> xs = fn + m.coneMu * ft;
    S y[4], x[4], r[4];
    for (int j = 0; j < 3; ++j) {
        marginN[j] = mn[j];
        y[j] = mn[j];
        x[j] = xs[j];
    }
    const bool quaternion =
        d.kind != DisplacementCase::Translation && d.kind != DisplacementCase::Triad;
    y[3] = quaternion ? d.qnorm : S(0);
    x[3] = quaternion ? d.qw : S(1);
    fastAtan2x4(y, x, r);
    for (int j = 0; j < 3; ++j) marginDeg[j] = r[j] * degPerRad;
    if (quaternion) d.angle = S(2) * r[3];  // in [0, pi]: w >= 0
}

}  // namespace trigrasp::grasp
