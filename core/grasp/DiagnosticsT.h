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
    S y[4], x[4], r[4];
    for (int j = 0; j < 3; ++j) {
        const S fn = ff[j].dot(n[j]);
        S t2 = ff[j].squaredNorm() - fn * fn;
        if (t2 < S(0)) t2 = S(0);
        const S ft = sqrt(t2);
        marginN[j] = m.coneMu * fn - ft;
        // atan(mu) - angle(f, n) = arg((1 + i mu)(fn - i ft))
        y[j] = marginN[j];
        x[j] = fn + m.coneMu * ft;
    }
    const bool quaternion = d.kind != DisplacementCase::Translation && d.kind != DisplacementCase::Triad;
    y[3] = quaternion ? d.qnorm : S(0);
    x[3] = quaternion ? d.qw : S(1);
    fastAtan2x4(y, x, r);
    for (int j = 0; j < 3; ++j) marginDeg[j] = r[j] * degPerRad;
    if (quaternion) d.angle = S(2) * r[3];  // in [0, pi]: w >= 0
}

}  // namespace trigrasp::grasp
