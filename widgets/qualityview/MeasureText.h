// How the window names and writes the grasp-quality measures
// (docs/quality.md): one translated title per measure, and a value with
// four significant digits in the user's locale.
#pragma once

#include <QString>
#include <array>
#include <optional>

#include "quality/Measure.h"

namespace trigrasp::widgets {

/// Every measure, in the order the panel lists them.
inline constexpr std::array<quality::Measure, 8> kAllMeasures{
    quality::Measure::EpsilonL1,         quality::Measure::EpsilonLinf,
    quality::Measure::GwsVolume,         quality::Measure::SigmaMin,
    quality::Measure::Isotropy,          quality::Measure::KPerWeight,
    quality::Measure::MaxForcePerWeight, quality::Measure::HoldingMargin};

/// "ε (L1)", "GWS volume", ... in the user's language.
QString measureTitle(quality::Measure m);
/// What a larger or smaller value means, for a tool tip.
QString measureHint(quality::Measure m);
/// VALUE with four significant digits in the user's locale; a dash for none.
QString formatMeasure(std::optional<double> value);

}  // namespace trigrasp::widgets
