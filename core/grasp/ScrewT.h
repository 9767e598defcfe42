// Screw parameters shown to the user (eqs 27, 28): translation, pitch d and
// the foot of the axis S_n, and the rotation axis and angle. Display only;
// not needed for the forces.
#pragma once

#include "grasp/DisplacementT.h"

namespace trigrasp::grasp {

template <class S>
struct ScrewT {
    V3<S> translation = V3<S>::Zero();  ///< objectNow = R objectInitial + t
    S pitch = 0;                        ///< d = s . (p2 - p1)
    bool hasAxisPoint = false;
    V3<S> axisPoint = V3<S>::Zero();
};

/// Needs rotationAxisT(d) first.
template <class S>
void screwParametersT(const FrameModelT<S>& m, const Tri<S>& tips, DisplacementT<S>& d,
                      ScrewT<S>& sc) {
    const V3<S>& p1 = m.tips0[0];
    const V3<S>& p2 = tips[0];
    const V3<S> dp = p2 - p1;
    if (d.kind == DisplacementCase::Translation) {
        sc.translation = dp;
        sc.pitch = dp.norm();
        d.hasAxis = sc.pitch > S(0);
        if (d.hasAxis) d.axis = dp * (S(1) / sc.pitch);
        sc.hasAxisPoint = false;
        return;
    }
    sc.translation = p2 - d.rotation * p1;
    sc.hasAxisPoint = d.hasAxis;
    if (!d.hasAxis) {
        sc.pitch = S(0);
        return;
    }
    const V3<S>& s = d.axis;
    sc.pitch = s.dot(dp);
    const V3<S> sp = p2 + p1;
    const S cotHalf = d.qw / d.qnorm;
    sc.axisPoint = (sp - s * s.dot(sp) + s.cross(dp) * cotHalf) * S(0.5);
}

}  // namespace trigrasp::grasp
