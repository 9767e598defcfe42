#include <Eigen/Geometry>
#include <cmath>
#include <limits>

#include "grasp/GraspModel.h"
#include "grasp/GraspTracker.h"

namespace trigrasp::grasp {
namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();
// Body vectors unchanged to within 16 ulps of the coordinates: no rotation.
constexpr double kTranslationTol2 = (16 * kEps) * (16 * kEps);
// Eq 26 in homogeneous form loses about 1/delta digits of the coordinates'
// round-off; delta = 1e-2 keeps R within ~1e2 eps |q| / L, so that an object
// far from the origin does not lose three digits to an axis 1e-3 off the
// plane (1e-10 at 100 m for a 5 cm grasp with delta = 1e-3, against 4e-14
// for the triad). Below it the axis lies within ~1e-2 of the contact plane.
constexpr double kDelta2 = 1e-4;
// In-plane formulas are exact only for an axis exactly in the plane; for an
// axis eta out of it their R is off by ~2 eta. The eq 26 pair must vanish to
// tau = 1e-13 relative (measured round-off for rotations above 0.3 rad at
// 1e-3 to 1e3 m: 4e-15), which keeps R within ~2e-13, as in the general case;
// anything between tau and delta takes the triad fit.
constexpr double kTau2 = 1e-26;
// Rigid to round-off: each squared edge length unchanged to within
// kRigid L (L + q0), L the longest edge and q0 the largest initial
// coordinate. Coordinates carry round-off of a few eps q0 (more if they come
// from a pose), so |x|^2 carries a few eps L q0; 128 eps leaves room for
// that and for the object moving a few times its distance from the origin.
constexpr double kRigid = 128 * kEps;
// In-plane formulas: sin(phi/2) >= 1e-2 (their error grows as 1/phi).
constexpr double kInPlaneMinSin2 = 1e-4;
// Slip: a pairwise fingertip distance changed by more than 1 % of the grasp.
constexpr double kSlipFraction = 1e-2;

M3<double> triad(const Vec3& v, const Vec3& u) {
    M3<double> t;
    t.col(0) = v.normalized();
    t.col(2) = v.cross(u).normalized();
    t.col(1) = t.col(2).cross(t.col(0));
    return t;
}

}  // namespace

FrameModelT<double> makeFrameModel(const GraspSpec& spec, const Triple& normals,
                                   const InitialGrasp& initial) {
    FrameModelT<double> m;
    for (int j = 0; j < 3; ++j) {
        m.tips0[j] = spec.contacts[j].position;
        m.normals0[j] = normals[j];
    }
    m.u0 = m.tips0[2] - m.tips0[1];
    m.v0 = m.tips0[0] - m.tips0[1];
    m.w0 = m.tips0[0] - m.tips0[2];
    m.plane0 = m.v0.cross(m.u0);
    m.triad0 = triad(m.v0, m.u0);
    m.lambda = initial.lambda;
    m.lambdaSigned = Vec3(-initial.lambda.x(), initial.lambda.y(), initial.lambda.z());
    m.coneMu = spec.friction.safetyFactor * spec.friction.mu0;
    m.coneM = 1 + m.coneMu * m.coneMu;
    m.coneAngleDeg = std::atan(m.coneMu) * 180.0 / M_PI;
    m.edge0[0] = m.u0.norm();
    m.edge0[1] = m.v0.norm();
    m.edge0[2] = m.w0.norm();
    m.edge0Sq[0] = m.u0.squaredNorm();
    m.edge0Sq[1] = m.v0.squaredNorm();
    m.edge0Sq[2] = m.w0.squaredNorm();
    const double u2 = m.u0.squaredNorm(), v2 = m.v0.squaredNorm();
    m.translationTol2Base = kTranslationTol2 * (m.tips0[1].squaredNorm() + u2 + v2);
    m.translationTol2Factor = 3 * kTranslationTol2;  // |q|^2 <= 3 max|q_i|^2
    m.generalCond = kDelta2 * 4 * (u2 + v2);
    m.edgeSelect = kDelta2;
    m.planeTol = kTau2 * 4 * (u2 + v2);
    const double longest = std::max({m.edge0[0], m.edge0[1], m.edge0[2]});
    double q0 = 0;
    for (const Vec3& t : m.tips0) q0 = std::max(q0, t.cwiseAbs().maxCoeff());
    m.rigidTol = kRigid * longest * (longest + q0);
    m.inPlaneMinSin2 = kInPlaneMinSin2;
    // A rigid turn about an in-plane axis moves the body vectors by
    // dd2 = 4 sin^2(phi/2) (|u_perp|^2 + |v_perp|^2) >= 4 sin^2(phi/2) |P|^2 / (|u0|^2 + |v0|^2)
    // (the smaller eigenvalue of u0 u0^T + v0 v0^T); with sin^2(phi/2) >= kInPlaneMinSin2,
    // a smaller motion is round-off (a 1e-15 m nudge of one tip), for which the
    // in-plane formulas make a half turn. A quarter of that bound, for margin.
    m.inPlaneMinMotion2 = kInPlaneMinSin2 * m.plane0.squaredNorm() / (u2 + v2);
    m.hasLimits = spec.maxForceNewton.has_value();
    for (int j = 0; j < 3; ++j)
        m.maxForce2[j] = m.hasLimits ? (*spec.maxForceNewton)[j] * (*spec.maxForceNewton)[j] : 0;
    m.minShape2x4 = 4 * kMinTriangleShape * kMinTriangleShape;
    m.slipTol = kSlipFraction * std::max({m.edge0[0], m.edge0[1], m.edge0[2]});
    return m;
}

}  // namespace trigrasp::grasp
