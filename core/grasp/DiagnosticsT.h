// Display diagnostics of one frame: the cone margins of the final forces
// against the safety cone (newtons and degrees) and the rotation angle of the
// quaternion cases. Their four atan2 are one fastAtan2x4 (two SSE2 registers
// for double). Not needed for the forces.
#pragma once

#include "grasp/DisplacementT.h"
#include "grasp/FastAtan.h"
#include "grasp/FrameModel.h"

namespace trigrasp::grasp {

/// Needs rotationAxisT(d) first (w >= 0 and |x|); sets d.angle in the
/// quaternion cases.
template <class S>
void diagnosticsT(const FrameModelT<S>& m, const Tri<S>& ff, const Tri<S>& n, DisplacementT<S>& d, S marginN[3],
                  S marginDeg[3]) {
    const S degPerRad = S(57.295779513082320876798154814105);
    const Lanes3<S> f[3] = {component(ff, 0), component(ff, 1), component(ff, 2)};
    const Lanes3<S> nn[3] = {component(n, 0), component(n, 1), component(n, 2)};
    const Lanes3<S> fn = dots(f, nn);
    const Lanes3<S> ft = (dots(f, f) - fn * fn).max(S(0)).sqrt();  // >= 0 exactly; clamp round-off
    const Lanes3<S> mn = m.coneMu * fn - ft;
    // atan(mu) - angle(f, n) = arg((1 + i mu)(fn - i ft))
    const Lanes3<S> xs = fn + m.coneMu * ft;
    S y[4], x[4], r[4];
    for (int j = 0; j < 3; ++j) {
        marginN[j] = mn[j];
        y[j] = mn[j];
        x[j] = xs[j];
    }
    const bool quaternion = d.kind != DisplacementCase::Translation && d.kind != DisplacementCase::Triad;
    y[3] = quaternion ? d.qnorm : S(0);
    x[3] = quaternion ? d.qw : S(1);
    fastAtan2x4(y, x, r);
    for (int j = 0; j < 3; ++j) marginDeg[j] = r[j] * degPerRad;
    if (quaternion) d.angle = S(2) * r[3];  // in [0, pi]: w >= 0
}

}  // namespace trigrasp::grasp
