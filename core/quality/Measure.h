// The measures a caller can rank or summarise by, with their names as the
// command line and the JSON write them (docs/quality.md).
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "quality/QualityTypes.h"

namespace trigrasp::quality {

enum class Measure {
    EpsilonL1,
    EpsilonLinf,
    GwsVolume,
    SigmaMin,
    Isotropy,
    KPerWeight,         ///< the paper's squeeze k* per unit weight; smaller is better
    MaxForcePerWeight,  ///< the paper's largest final fingertip force per unit weight; smaller
    HoldingMargin,      ///< needs force limits
};

/// "epsilon_l1", "epsilon_linf", "gws_volume", "sigma_min", "isotropy",
/// "k_star_per_weight", "max_force_per_weight", "holding_margin".
const char* measureName(Measure m);
std::optional<Measure> parseMeasure(std::string_view name);
/// Every name, comma-separated, for messages.
std::string measureNames();

/// True for the measures where a smaller value is the better grasp.
inline bool smallerIsBetter(Measure m) {
    return m == Measure::KPerWeight || m == Measure::MaxForcePerWeight;
}
/// True for the measures of the paper's pipeline (they need the weight and
/// the safety factor, not only the wrench space).
inline bool isHoldingMeasure(Measure m) {
    return m == Measure::KPerWeight || m == Measure::MaxForcePerWeight ||
           m == Measure::HoldingMargin;
}

/// The wrench-space value of M (M not a holding measure).
double wrenchValue(const WrenchQuality& q, Measure m);
/// The holding value of M, none where it is not defined (infeasible, no limits).
std::optional<double> holdingValue(const HoldingQuality& q, Measure m);
/// The parts of the wrench space that M needs.
MeasureSet measuresFor(Measure m);

}  // namespace trigrasp::quality
