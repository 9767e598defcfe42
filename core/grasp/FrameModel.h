// Constants of one grasp that the per-frame stages need, derived once from
// the initial grasp (model and data apart: the tracker builds this at
// construction; update() only reads it). Templated on the scalar so the
// operation counter can run the same stages.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>

namespace trigrasp::grasp {

template <class S>
using V3 = Eigen::Matrix<S, 3, 1>;
template <class S>
using M3 = Eigen::Matrix<S, 3, 3>;
template <class S>
using Tri = std::array<V3<S>, 3>;
/// One number per finger, the fingers as lanes: coefficient-wise arithmetic
/// (packed for double), counted per coefficient on the counting scalar.
template <class S>
using Lanes3 = Eigen::Array<S, 3, 1>;

/// Component i of the three vectors of a triple, as lanes.
template <class S>
Lanes3<S> component(const Tri<S>& t, int i) {
    return Lanes3<S>(t[0][i], t[1][i], t[2][i]);
}

/// Per-finger dot products a_j . b_j from the components of two triples.
template <class S>
Lanes3<S> dots(const Lanes3<S> (&a)[3], const Lanes3<S> (&b)[3]) {
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

template <class S>
struct FrameModelT {
    Tri<S> tips0{};          ///< p1, q1, r1: fingers 1, 2, 3 at the initial grasp
    Tri<S> normals0{};       ///< unit inward normals at the initial grasp
    V3<S> u0, v0, w0;        ///< body vectors r-q, p-q, p-r at the initial grasp
    V3<S> plane0;            ///< v0 x u0, normal of the initial contact plane
    M3<S> triad0;            ///< columns e1, e2, e3 of the initial orthonormal triad
    V3<S> lambda;            ///< Fg = N lambda
    V3<S> lambdaSigned;      ///< (-l1, l2, l3): Fg from the body vectors v, w, u without negations
    S coneM = 0;             ///< 1 + mu^2, mu = sf * mu0 (safety cone)
    S coneMu = 0;            ///< mu
    S coneAngleDeg = 0;      ///< atan(mu) in degrees
    S edge0[3] = {0, 0, 0};  ///< |u0|, |v0|, |w0|
    S edge0Sq[3] = {0, 0, 0};  ///< |u0|^2, |v0|^2, |w0|^2
    // Dimensionless dispatch tests, scaled once by the grasp size:
    S translationTol2Base = 0;    ///< (c eps)^2 (|q0|^2 + |u0|^2 + |v0|^2)
    S translationTol2Factor = 0;  ///< 3 (c eps)^2, times max|q_now coordinate|^2
    S generalCond = 0;            ///< delta^2 * 4 (|u0|^2 + |v0|^2)
    S edgeSelect =
        0;  ///< delta^2: in-plane formula from v when |dv|^2 >= delta^2 (|du|^2 + |dv|^2)
    S planeTol =
        0;  ///< tau^2 * 4 (|u0|^2 + |v0|^2): axis in the plane to round-off when k <= planeTol dd2
    S rigidTol = 0;           ///< m^2: rigid to round-off when every | |x|^2 - |x0|^2 | <= rigidTol
    S inPlaneMinSin2 = 0;     ///< in-plane formulas only for sin^2(phi/2) >= this
    S inPlaneMinMotion2 = 0;  ///< ... and only for |du|^2 + |dv|^2 >= this (m^2)
    bool hasLimits = false;
    S maxForce2[3] = {0, 0, 0};  ///< f_max^2 per finger
    S slipTol = 0;               ///< metres
    S minShape2x4 = 0;           ///< 4 kMinTriangleShape^2 (see thinTriangleT)
};

template <class S>
FrameModelT<S> castFrameModel(const FrameModelT<double>& m) {
    FrameModelT<S> r;
    for (int j = 0; j < 3; ++j) {
        r.tips0[j] = m.tips0[j].template cast<S>();
        r.normals0[j] = m.normals0[j].template cast<S>();
        r.edge0[j] = m.edge0[j];
        r.edge0Sq[j] = m.edge0Sq[j];
        r.maxForce2[j] = m.maxForce2[j];
    }
    r.u0 = m.u0.template cast<S>();
    r.v0 = m.v0.template cast<S>();
    r.w0 = m.w0.template cast<S>();
    r.plane0 = m.plane0.template cast<S>();
    r.triad0 = m.triad0.template cast<S>();
    r.lambda = m.lambda.template cast<S>();
    r.lambdaSigned = m.lambdaSigned.template cast<S>();
    r.coneM = m.coneM;
    r.coneMu = m.coneMu;
    r.coneAngleDeg = m.coneAngleDeg;
    r.translationTol2Base = m.translationTol2Base;
    r.translationTol2Factor = m.translationTol2Factor;
    r.generalCond = m.generalCond;
    r.edgeSelect = m.edgeSelect;
    r.planeTol = m.planeTol;
    r.rigidTol = m.rigidTol;
    r.inPlaneMinSin2 = m.inPlaneMinSin2;
    r.inPlaneMinMotion2 = m.inPlaneMinMotion2;
    r.hasLimits = m.hasLimits;
    r.slipTol = m.slipTol;
    r.minShape2x4 = m.minShape2x4;
    return r;
}

}  // namespace trigrasp::grasp
