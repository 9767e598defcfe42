// Robust versions of the measures (docs/quality.md): the probability of
// force closure, and the mean and 5 % quantile of one measure, over N grasps
// whose friction coefficient is drawn from [mu0 - dmu, mu0 + dmu] and whose
// contacts are moved by up to delta along the surface. Seeded.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>

#include "quality/Measure.h"
#include "quality/WrenchSpace.h"

namespace trigrasp::quality {

struct RobustOptions {
    int samples = 100;  ///< N >= 1
    double dmu = 0.0;   ///< >= 0 and < mu0
    double dpos = 0.0;  ///< delta, metres, >= 0
    std::uint64_t seed = 1;
};

/// Maps a point off the surface (a contact moved in its tangent plane) to
/// the nearest surface point and its inward normal; false when there is none.
using SurfaceProjector = std::function<bool(const Vec3& point, grasp::Contact& onSurface)>;
/// The value of a holding measure at one perturbed grasp (the wrench-space
/// ones are read from the WrenchQuality); none where it is not defined.
using HoldingEvaluator = std::function<std::optional<double>(const WrenchGrasp& perturbed)>;

struct RobustResult {
    int samples = 0;
    double forceClosureProbability = 0.0;  ///< fraction of samples in force closure
    int defined = 0;                       ///< samples where the measure is defined
    double mean = 0.0;                     ///< over the defined samples
    double quantile05 = 0.0;               ///< linear interpolation between order statistics
};

/// Throws InputError for bad options. PROJECT may be empty: contacts then
/// stay in their tangent plane with their normal. HOLDING is needed for the
/// holding measures.
RobustResult robustQuality(const WrenchGrasp& grasp, Measure measure, const RobustOptions& options,
                           const SurfaceProjector& project = {},
                           const HoldingEvaluator& holding = {});

/// The Q quantile (0..1) of VALUES, which it sorts: (n-1) Q between order
/// statistics, linearly interpolated. 0 for no values.
double quantile(std::vector<double>& values, double q);

}  // namespace trigrasp::quality
