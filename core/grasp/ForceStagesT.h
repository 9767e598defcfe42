// Per-frame force stages (docs/algorithm.md sections 5, 6): the current grasping
// force N(tips) lambda and normals R n, then c0 c1 c2, a_j, the smallest k
// (with force-limit intervals), and the final forces. Templated on the scalar.
#pragma once

#include <algorithm>
#include <array>

#include "grasp/FrameModel.h"
#include "grasp/GraspTypes.h"
#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace trigrasp::grasp {

/// body: the current body vectors u = r3-r2, v = r1-r2, w = r1-r3 of the
/// displacement stage (the differences N(tips) is made of).
template <class S>
void graspForceT(const FrameModelT<S>& m, const Tri<S>& body, const M3<S>& rot, Tri<S>& fg,
                 Tri<S>& n) {
    // fg_1 = l1 e12 + l2 e13, fg_2 = -l1 e12 + l3 e23, fg_3 = -l2 e13 - l3 e23
    // with e12 = -v, e13 = -w, e23 = u: three products, each used by two
    // fingers, the sign of l1 folded into the model, and no negations.
    const V3<S> p = body[1] * m.lambdaSigned[0], q = body[2] * m.lambdaSigned[1],
                r = body[0] * m.lambdaSigned[2];
    fg[0] = p - q;
    fg[1] = r - p;
    fg[2] = q - r;
    for (int j = 0; j < 3; ++j) n[j] = rot * m.normals0[j];
}

/// What internalForceT computes, with ForceSolution's field names: the
/// tracker passes its ForceSolution itself (no copy), the operation counter
/// this struct on the counting scalar.
template <class S>
struct InternalT {
    std::array<S, 3> c0, c1, c2, kLowerBounds;  ///< kLowerBounds: the raw a_j
    std::array<bool, 3> hasLowerBound{};
    S k = 0;
    int criticalFinger = 0;
    int limitFinger = 0;
    Tri<S> finalForce;
    StepFailure failure = StepFailure::None;
    int failingFinger = 0;
    S failingForceNewton = 0;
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

/// a_j of the three fingers, lowerBoundK lane by lane.
template <class S>
void lowerBoundsK(const S c0[3], const S c1[3], const S c2[3], S a[3]) {
    for (int j = 0; j < 3; ++j) a[j] = lowerBoundK(c0[j], c1[j], c2[j]);
}

#if defined(__SSE2__)
namespace lanes {
/// lowerBoundK on the two lanes of an SSE2 register: the same operations,
/// the branch on the sign of c1 made a select.
inline __m128d lowerBoundPair(__m128d c0, __m128d c1, __m128d c2) {
    const __m128d zero = _mm_setzero_pd();
    const __m128d disc =
        _mm_max_pd(zero, _mm_sub_pd(_mm_mul_pd(c1, c1), _mm_mul_pd(c0, c2)));  // NaN stays NaN
    const __m128d sq = _mm_sqrt_pd(disc);
    const __m128d pos = _mm_cmpge_pd(c1, zero);
    const __m128d absC0 = _mm_andnot_pd(_mm_set1_pd(-0.0), c0);
    const __m128d num = _mm_or_pd(_mm_and_pd(pos, _mm_add_pd(c1, sq)), _mm_andnot_pd(pos, c2));
    const __m128d den = _mm_or_pd(_mm_and_pd(pos, absC0), _mm_andnot_pd(pos, _mm_sub_pd(sq, c1)));
    return _mm_div_pd(num, den);
}
}  // namespace lanes

/// Two SSE2 registers of lowerBoundK (the fourth lane idle); the same values
/// bit for bit (tested).
inline void lowerBoundsK(const double c0[3], const double c1[3], const double c2[3], double a[3]) {
    const __m128d lo = lanes::lowerBoundPair(_mm_set_pd(c0[1], c0[0]), _mm_set_pd(c1[1], c1[0]),
                                             _mm_set_pd(c2[1], c2[0]));
    const __m128d hi =
        lanes::lowerBoundPair(_mm_set_pd(-1.0, c0[2]), _mm_set_sd(c1[2]), _mm_set_sd(c2[2]));
    a[0] = _mm_cvtsd_f64(lo);
    a[1] = _mm_cvtsd_f64(_mm_unpackhi_pd(lo, lo));
    a[2] = _mm_cvtsd_f64(hi);
}
#endif

/// Force limits: |fm + k fg|^2 <= fmax^2 per finger, intersected with [k, inf).
template <class S, class Out>
void applyForceLimits(const FrameModelT<S>& m, const Tri<S>& fm, const Tri<S>& fg, Out& o) {
    S lo = o.k, hi = S(0);
    int raisedBy = 0;  // the finger whose limit gives the largest lower end
    bool bounded = false, empty = false;
    for (int j = 0; j < 3; ++j) {
        const S a = fg[j].squaredNorm(), b = fg[j].dot(fm[j]),
                c = fm[j].squaredNorm() - m.maxForce2[j];
        const S disc = b * b - a * c;
        if (disc < S(0)) {
            empty = true;
            continue;
        }
        const S sq = sqrt(disc);
        const S kLo = (-b - sq) / a, kHi = (-b + sq) / a;
        if (kLo > lo) {
            lo = kLo;
            raisedBy = j + 1;
        }
        if (!bounded || kHi < hi) hi = kHi;
        bounded = true;
    }
    if (!empty && lo <= hi) {
        o.k = lo;
        o.limitFinger = raisedBy;  // 0 when the cones alone set k
        // Raised from 0 by a limit alone (every a_j < 0): the critical finger is
        // still the one with the largest a_j, the lowest on a tie.
        if (o.k > S(0) && o.criticalFinger == 0) {
            o.criticalFinger = 1;
            for (int j = 1; j < 3; ++j)
                if (o.kLowerBounds[j] > o.kLowerBounds[o.criticalFinger - 1])
                    o.criticalFinger = j + 1;
        }
        return;
    }
    o.failure = StepFailure::OverForceLimit;
    S worst = S(-1);  // the finger most over its limit at the smallest cone-feasible k
    for (int j = 0; j < 3; ++j) {
        const S f2 = (fm[j] + fg[j] * o.k).squaredNorm(), over = f2 - m.maxForce2[j];
        if (over > worst) {
            worst = over;
            o.failingFinger = j + 1;
            o.failingForceNewton = sqrt(f2);
        }
    }
}

/// Out: InternalT<S>, or ForceSolution for S = double.
template <class S, class Out>
void internalForceT(const FrameModelT<S>& m, const Tri<S>& fm, const Tri<S>& fg, const Tri<S>& n,
                    Out& o) {
    o.failure = StepFailure::None;
    o.failingFinger = 0;
    o.k = S(0);
    o.criticalFinger = 0;
    o.limitFinger = 0;
    // The fingers as lanes: five dot products per finger from three triples,
    // each one packed across the fingers.
    const Lanes3<S> g[3] = {component(fg, 0), component(fg, 1), component(fg, 2)};
    const Lanes3<S> f[3] = {component(fm, 0), component(fm, 1), component(fm, 2)};
    const Lanes3<S> nn[3] = {component(n, 0), component(n, 1), component(n, 2)};
    const Lanes3<S> fgn = dots(g, nn), fmn = dots(f, nn), mfgn = m.coneM * fgn;
    const Lanes3<S> c0 = dots(g, g) - mfgn * fgn;
    const Lanes3<S> c1 = dots(g, f) - mfgn * fmn;
    const Lanes3<S> c2 = dots(f, f) - m.coneM * fmn * fmn;
    // All three a_j at once; a finger outside its cone has none, and its lane
    // (whatever it holds) is not read.
    S a[3];
    lowerBoundsK(c0.data(), c1.data(), c2.data(), a);
    for (int j = 0; j < 3; ++j) {
        o.c0[j] = c0[j];
        o.c1[j] = c1[j];
        o.c2[j] = c2[j];
        if (!(c0[j] < S(0) && fgn[j] > S(0))) {  // fg not strictly inside the safety cone
            o.kLowerBounds[j] = S(0);
            o.hasLowerBound[j] = false;
            if (o.failure == StepFailure::None) {
                o.failure = StepFailure::NoFiniteK;
                o.failingFinger = j + 1;
            }
            continue;
        }
        o.kLowerBounds[j] = a[j];
        o.hasLowerBound[j] = true;
        const bool raise = a[j] > o.k;
        o.k = std::max(o.k, a[j]);  // maxsd, not a branch: which finger is critical is random
        o.criticalFinger = raise ? j + 1 : o.criticalFinger;
    }
    if (o.failure == StepFailure::None && m.hasLimits) applyForceLimits(m, fm, fg, o);
    for (int j = 0; j < 3; ++j) o.finalForce[j] = fm[j] + fg[j] * o.k;
}

/// Relative spread of a_j within which fingers tie for "critical": the a_j
/// of a symmetric grasp are equal, but their round-off made the finger named
/// depend on it (finger 2 of a symmetric disc, equal to 4e-16). A turned and
/// shifted disc spreads them by up to 3e-14, and round-off of coordinates
/// far from the origin grows with |q| / L; 1e-9 of k stays far above that and
/// far below any difference that matters to a hand.
inline constexpr double kCriticalTie = 1e-9;

/// The critical finger (display): among the fingers whose a_j is within
/// kCriticalTie of the largest, the lowest. Keeps 0 (no finger critical).
template <class S>
void resolveCriticalTie(const std::array<S, 3>& a, int& critical) {
    using std::abs;
    if (critical == 0) return;
    const S top = a[critical - 1];
    const S floor = top - abs(top) * S(kCriticalTie);
    for (int j = 0; j + 1 < critical; ++j)
        if (a[j] >= floor) {
            critical = j + 1;
            return;
        }
}

/// True when the current fingertips are collinear or coincident for the
/// model, by the test the contacts pass (2 area / longest edge^2 >
/// kMinTriangleShape), from the squared edge lengths alone:
/// 16 area^2 = 4 |u|^2 |v|^2 - (|u|^2 + |v|^2 - |w|^2)^2. Its cancellation
/// (~eps longest^4) is far below the threshold (1e-12 longest^4).
template <class S>
bool thinTriangleT(const FrameModelT<S>& m, const S (&len2)[3]) {
    S longest = len2[0];
    if (len2[1] > longest) longest = len2[1];
    if (len2[2] > longest) longest = len2[2];
    const S c = len2[0] + len2[1] - len2[2];
    const S area16 = S(4) * len2[0] * len2[1] - c * c;
    return !(area16 >
             m.minShape2x4 * (longest * longest));  // (2 area / longest^2)^2 > kMinTriangleShape^2
}

/// Largest change of a pairwise fingertip distance (metres), from the
/// squared lengths of the current body vectors u, v, w.
template <class S>
S rigidityResidualT(const FrameModelT<S>& m, const S (&len2)[3]) {
    using std::abs;
    S worst = S(0);
    for (int i = 0; i < 3; ++i) {
        const S d = abs(sqrt(len2[i]) - m.edge0[i]);
        if (d > worst) worst = d;
    }
    return worst;
}

}  // namespace trigrasp::grasp
