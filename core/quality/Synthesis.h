// Grasp synthesis (docs/quality.md, "Synthesis"): over every triple of
// surface samples, the best K grasps by a measure, spread over the surface.
// Epsilon L1 is searched exactly by branch and bound (DirectionBound.h): a
// triple is evaluated by Qhull only when its bound beats the current
// threshold, so the best grasp is the one an exhaustive search over the same
// samples finds. Multi-threaded, with progress and cancel.
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <optional>
#include <vector>

#include "quality/Measure.h"
#include "quality/QualityTypes.h"
#include "quality/SurfaceSamples.h"

namespace trigrasp::quality {

struct SynthesisOptions {
    int top = 5;  ///< K >= 1
    Measure measure = Measure::EpsilonL1;
    int edges = kDefaultEdges;
    double mu = 0.6;                    ///< physical cone mu0
    double characteristicLength = 1.0;  ///< metres
    Vec3 centerOfMass = Vec3::Zero();
    double minDistance = 0.0;  ///< between any two contacts of a grasp, metres
    /// Two grasps closer than this (the largest distance between matched
    /// contacts, under the best matching) are one: the better is kept.
    /// < 0: a tenth of the characteristic length.
    double spread = -1.0;
    /// Grasps whose epsilon L1 is below this fraction of the best are not
    /// listed (it bounds the search); the best is always found.
    double keepFraction = 0.5;
    int threads = 0;  ///< 0: the machine's cores
    /// Fraction done, from the worker threads one at a time; false cancels.
    std::function<bool(double fraction)> progress;
    /// When set and true, the search stops within one pair of a row (the
    /// window's Cancel); progress() returning false stops it when a row ends.
    const std::atomic<bool>* cancel = nullptr;
    /// The value of a holding measure for one grasp (needed for those).
    std::function<std::optional<double>(const WrenchGrasp&)> holding;
};

struct SynthesisGrasp {
    std::array<int, 3> samples{};  ///< indices into the samples
    WrenchGrasp grasp;
    WrenchQuality quality;        ///< every wrench-space measure
    std::optional<double> score;  ///< the ranking measure's value (none: undefined)
};

struct SynthesisResult {
    std::vector<SynthesisGrasp> grasps;  ///< best first
    bool cancelled = false;
    std::int64_t triples = 0;    ///< triples with i < j < k
    std::int64_t bounded = 0;    ///< passed the coarse bound
    std::int64_t evaluated = 0;  ///< hulls computed
};

/// Throws InputError for bad options (K < 1, edges out of range, no samples).
SynthesisResult synthesize(const std::vector<SurfacePoint>& samples, const SynthesisOptions& o);

/// The largest distance between matched contacts under the best of the six matchings.
double graspDistance(const std::array<Vec3, 3>& a, const std::array<Vec3, 3>& b);

}  // namespace trigrasp::quality
