#include "quality/RobustQuality.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <string>

#include "quality/FrictionCone.h"

namespace trigrasp::quality {

namespace {

double unit(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

void checkOptions(const WrenchGrasp& g, const RobustOptions& o) {
    if (o.samples < 1)
        throw grasp::InputError(
            Text(TG_TEXT("trigrasp::quality", "robust samples: expected at least 1, got %1"),
                 {std::to_string(o.samples)}));
    if (!(o.dmu >= 0.0) || !(o.dmu < g.mu))
        throw grasp::InputError(
            Text(TG_TEXT("trigrasp::quality",
                         "dmu: expected a number from 0 up to mu (%1), not included, got %2"),
                 {grasp::formatNumber(g.mu), grasp::formatNumber(o.dmu)}));
    if (!(o.dpos >= 0.0) || !std::isfinite(o.dpos))
        throw grasp::InputError(
            Text(TG_TEXT("trigrasp::quality", "dpos: expected a finite length >= 0, got %1"),
                 {grasp::formatNumber(o.dpos)}));
}

}  // namespace

double quantile(std::vector<double>& values, double q) {
    if (values.empty()) return 0.0;
    std::sort(values.begin(), values.end());
    const double at = q * static_cast<double>(values.size() - 1);
    const auto lo = static_cast<std::size_t>(std::floor(at));
    const std::size_t hi = std::min(lo + 1, values.size() - 1);
    return values[lo] + (at - static_cast<double>(lo)) * (values[hi] - values[lo]);
}

RobustResult robustQuality(const WrenchGrasp& grasp, Measure measure, const RobustOptions& options,
                           const SurfaceProjector& project, const HoldingEvaluator& holding) {
    checkWrenchGrasp(grasp);
    checkOptions(grasp, options);
    std::mt19937_64 rng(options.seed);
    WrenchSpace space;
    MeasureSet which = measuresFor(measure);
    which.epsilonL1 = true;  // force closure is counted for every measure
    std::vector<double> values;
    values.reserve(static_cast<std::size_t>(options.samples));
    int closed = 0;
    for (int s = 0; s < options.samples; ++s) {
        WrenchGrasp g = grasp;
        g.mu = grasp.mu + options.dmu * (2.0 * unit(rng) - 1.0);
        for (auto& c : g.contacts) {
            // Uniform on the disc of radius delta in the contact's tangent plane.
            const Vec3 n = c.normalInward.normalized();
            const Vec3 t1 = firstEdgeTangent(n), t2 = n.cross(t1);
            const double r = options.dpos * std::sqrt(unit(rng));
            const double a = 2.0 * std::numbers::pi * unit(rng);
            const Vec3 moved = c.position + r * (std::cos(a) * t1 + std::sin(a) * t2);
            grasp::Contact on{moved, n};
            if (!project || !project(moved, on)) on = {moved, n};
            c = on;
        }
        const WrenchQuality q = space.evaluate(g, which);
        closed += q.forceClosure ? 1 : 0;
        if (isHoldingMeasure(measure)) {
            if (!holding) continue;
            if (const auto v = holding(g)) values.push_back(*v);
        } else
            values.push_back(wrenchValue(q, measure));
    }
    RobustResult r;
    r.samples = options.samples;
    r.forceClosureProbability = static_cast<double>(closed) / options.samples;
    r.defined = static_cast<int>(values.size());
    double sum = 0.0;
    for (double v : values) sum += v;
    r.mean = values.empty() ? 0.0 : sum / static_cast<double>(values.size());
    r.quantile05 = quantile(values, 0.05);
    return r;
}

}  // namespace trigrasp::quality
