#include "quality/HoldingMeasure.h"

#include <cmath>
#include <limits>

#include "grasp/GraspTracker.h"

namespace trigrasp::quality {

namespace {

// Largest force over its limit at squeeze K: the quantity the margin minimises.
double worstRatio(const grasp::Triple& fm, const grasp::Triple& fg, double k,
                  const std::array<double, 3>& limit) {
    double r = 0.0;
    for (int j = 0; j < 3; ++j) r = std::max(r, (fm[j] + k * fg[j]).norm() / limit[j]);
    return r;
}

}  // namespace

double holdingMargin(const grasp::Triple& fm, const grasp::Triple& fg, double kMin,
                     const std::array<double, 3>& limit) {
    // The ratio is a maximum of convex functions of k; past kHi every finger
    // j with fg_j != 0 alone exceeds the ratio at kMin, so the minimum lies
    // in [kMin, kHi].
    const double atMin = worstRatio(fm, fg, kMin, limit);
    double kHi = kMin;
    for (int j = 0; j < 3; ++j)
        if (fg[j].norm() > 0.0)
            kHi = std::max(kHi, (atMin * limit[j] + fm[j].norm()) / fg[j].norm());
    double lo = kMin, hi = kHi;
    const double g = (std::sqrt(5.0) - 1.0) / 2.0;
    double a = hi - g * (hi - lo), b = lo + g * (hi - lo);
    double fa = worstRatio(fm, fg, a, limit), fb = worstRatio(fm, fg, b, limit);
    for (int it = 0; it < 200 && hi - lo > 1e-15 * std::max(1.0, std::abs(hi)); ++it) {
        if (fa <= fb) {
            hi = b;
            b = a;
            fb = fa;
            a = hi - g * (hi - lo);
            fa = worstRatio(fm, fg, a, limit);
        } else {
            lo = a;
            a = b;
            fa = fb;
            b = lo + g * (hi - lo);
            fb = worstRatio(fm, fg, b, limit);
        }
    }
    const double best = std::min({atMin, fa, fb});
    return best > 0.0 ? 1.0 / best : std::numeric_limits<double>::infinity();
}

HoldingQuality holdingQuality(const grasp::GraspSpec& spec, const Vec3& com, const Vec3& gravity,
                              double weightNewton) {
    HoldingQuality q;
    grasp::GraspSpec cones = spec;
    cones.maxForceNewton.reset();  // k* from the cones alone; the limits enter the margin
    try {
        const grasp::GraspTracker tracker(cones);
        if (!tracker.initial().feasible) return q;
        // A unit weight: the mass whose weight is one newton.
        const Vec3 unitWeight = gravity.normalized();
        grasp::Wrench w;
        w.head<3>() = -unitWeight;
        w.tail<3>() = -com.cross(unitWeight);
        grasp::ForceSolution s;
        tracker.update(tracker.tipsInitial(), w, s);
        if (!s.feasible) return q;
        q.feasible = true;
        q.kPerWeight = s.k;
        for (const Vec3& f : s.finalForce)
            q.maxForcePerWeight = std::max(q.maxForcePerWeight, f.norm());
        if (spec.maxForceNewton && weightNewton > 0.0)
            q.margin = holdingMargin(s.manipulationForce, s.graspForce, s.k, *spec.maxForceNewton) /
                       weightNewton;
    } catch (const grasp::InputError&) {
        // Collinear or coincident contacts: no grasp matrix, nothing held.
    }
    return q;
}

}  // namespace trigrasp::quality
