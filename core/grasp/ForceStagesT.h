// Per-frame force stages (ALGORITHM.md sections 5, 6): the current grasping
// force N(tips) lambda and normals R n, then c0 c1 c2, a_j, the smallest k
// (with force-limit intervals), and the final forces. Templated on the scalar.
#pragma once

#include "grasp/FastAtan.h"
#include "grasp/FrameModel.h"
#include "grasp/GraspTypes.h"

#include <algorithm>

namespace trigrasp::grasp {

/// body: the current body vectors u = r3-r2, v = r1-r2, w = r1-r3 of the
/// displacement stage (the differences N(tips) is made of).
template <class S>
void graspForceT(const FrameModelT<S>& m, const Tri<S>& body, const M3<S>& rot, Tri<S>& fg, Tri<S>& n) {
    // fg_1 = l1 e12 + l2 e13, fg_2 = -l1 e12 + l3 e23, fg_3 = -l2 e13 - l3 e23
    // with e12 = -v, e13 = -w, e23 = u: three products, each used by two
    // fingers, the sign of l1 folded into the model, and no negations.
    const V3<S> p = body[1] * m.lambdaSigned[0], q = body[2] * m.lambdaSigned[1], r = body[0] * m.lambdaSigned[2];
    fg[0] = p - q;
    fg[1] = r - p;
    fg[2] = q - r;
    for (int j = 0; j < 3; ++j) n[j] = rot * m.normals0[j];
}

template <class S>
struct InternalT {
    S c0[3], c1[3], c2[3], a[3];
    S k = 0;
    int critical = 0;
    Tri<S> ff;
    StepFailure failure = StepFailure::None;
    int failingFinger = 0;
    S failingForce = 0;
};

/// a_j = (c1 + sqrt(c1^2 - c0 c2)) / (-c0), evaluated without cancellation.
template <class S>
S lowerBoundK(S c0, S c1, S c2) {
    using std::abs;
    S disc = c1 * c1 - c0 * c2;
    if (disc < S(0)) disc = S(0);  // >= 0 exactly; clamp round-off
    const S sq = sqrt(disc);
    // c0 < 0, so -c0 = |c0|; for c1 < 0 the same value without cancellation
    return c1 >= S(0) ? (c1 + sq) / abs(c0) : c2 / (sq - c1);
}

/// Force limits: |fm + k fg|^2 <= fmax^2 per finger, intersected with [k, inf).
template <class S>
void applyForceLimits(const FrameModelT<S>& m, const Tri<S>& fm, const Tri<S>& fg, InternalT<S>& o) {
    S lo = o.k, hi = S(0);
    bool bounded = false, empty = false;
    for (int j = 0; j < 3; ++j) {
        const S a = fg[j].squaredNorm(), b = fg[j].dot(fm[j]), c = fm[j].squaredNorm() - m.maxForce2[j];
        const S disc = b * b - a * c;
        if (disc < S(0)) { empty = true; continue; }
        const S sq = sqrt(disc);
        const S kLo = (-b - sq) / a, kHi = (-b + sq) / a;
        if (kLo > lo) lo = kLo;
        if (!bounded || kHi < hi) hi = kHi;
        bounded = true;
    }
    if (!empty && lo <= hi) { o.k = lo; return; }
    o.failure = StepFailure::OverForceLimit;
    S worst = S(-1);  // the finger most over its limit at the smallest cone-feasible k
    for (int j = 0; j < 3; ++j) {
        const S f2 = (fm[j] + fg[j] * o.k).squaredNorm(), over = f2 - m.maxForce2[j];
        if (over > worst) { worst = over; o.failingFinger = j + 1; o.failingForce = sqrt(f2); }
    }
}

template <class S>
void internalForceT(const FrameModelT<S>& m, const Tri<S>& fm, const Tri<S>& fg, const Tri<S>& n, InternalT<S>& o) {
    o.failure = StepFailure::None;
    o.failingFinger = 0;
    o.k = S(0);
    o.critical = 0;
    for (int j = 0; j < 3; ++j) {
        const S fgn = fg[j].dot(n[j]), fmn = fm[j].dot(n[j]), mfgn = m.coneM * fgn;
        o.c0[j] = fg[j].squaredNorm() - mfgn * fgn;
        o.c1[j] = fg[j].dot(fm[j]) - mfgn * fmn;
        o.c2[j] = fm[j].squaredNorm() - m.coneM * fmn * fmn;
        if (!(o.c0[j] < S(0)) || !(fgn > S(0))) {  // fg not strictly inside the safety cone
            o.a[j] = S(0);
            if (o.failure == StepFailure::None) { o.failure = StepFailure::NoFiniteK; o.failingFinger = j + 1; }
            continue;
        }
        o.a[j] = lowerBoundK(o.c0[j], o.c1[j], o.c2[j]);
        const bool raise = o.a[j] > o.k;
        o.k = std::max(o.k, o.a[j]);  // maxsd, not a branch: which finger is critical is random
        o.critical = raise ? j + 1 : o.critical;
    }
    if (o.failure == StepFailure::None && m.hasLimits) applyForceLimits(m, fm, fg, o);
    for (int j = 0; j < 3; ++j) o.ff[j] = fm[j] + fg[j] * o.k;
}

/// Diagnostics shown to the user: cone margins (N and degrees) against the safety cone.
template <class S>
void coneMarginsT(const FrameModelT<S>& m, const Tri<S>& ff, const Tri<S>& n, S marginN[3], S marginDeg[3]) {
    const S degPerRad = S(57.295779513082320876798154814105);
    for (int j = 0; j < 3; ++j) {
        const S fn = ff[j].dot(n[j]);
        S t2 = ff[j].squaredNorm() - fn * fn;
        if (t2 < S(0)) t2 = S(0);
        const S ft = sqrt(t2);
        marginN[j] = m.coneMu * fn - ft;
        // atan(mu) - angle(f, n) = arg((1 + i mu)(fn - i ft))
        marginDeg[j] = fastAtan2(marginN[j], fn + m.coneMu * ft) * degPerRad;
    }
}

/// Largest change of a pairwise fingertip distance (metres), from the
/// current body vectors u, v, w.
template <class S>
S rigidityResidualT(const FrameModelT<S>& m, const Tri<S>& e) {
    using std::abs;
    S worst = S(0);
    for (int i = 0; i < 3; ++i) {
        const S d = abs(e[i].norm() - m.edge0[i]);
        if (d > worst) worst = d;
    }
    return worst;
}

}  // namespace trigrasp::grasp
