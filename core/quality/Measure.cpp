#include "quality/Measure.h"

#include <array>
#include <utility>

namespace trigrasp::quality {

namespace {

constexpr std::array<std::pair<Measure, const char*>, 8> kNames{{
    {Measure::EpsilonL1, "epsilon_l1"},
    {Measure::EpsilonLinf, "epsilon_linf"},
    {Measure::GwsVolume, "gws_volume"},
    {Measure::SigmaMin, "sigma_min"},
    {Measure::Isotropy, "isotropy"},
    {Measure::KPerWeight, "k_star_per_weight"},
    {Measure::MaxForcePerWeight, "max_force_per_weight"},
    {Measure::HoldingMargin, "holding_margin"},
}};

}  // namespace

const char* measureName(Measure m) {
    for (const auto& [k, name] : kNames)
        if (k == m) return name;
    return "";
}

std::optional<Measure> parseMeasure(std::string_view name) {
    for (const auto& [k, n] : kNames)
        if (name == n) return k;
    return std::nullopt;
}

std::string measureNames() {
    std::string s;
    for (const auto& [k, name] : kNames) s += (s.empty() ? "" : ", ") + std::string(name);
    return s;
}

double wrenchValue(const WrenchQuality& q, Measure m) {
    switch (m) {
        case Measure::EpsilonL1:
            return q.epsilonL1;
        case Measure::EpsilonLinf:
            return q.epsilonLinf;
        case Measure::GwsVolume:
            return q.gwsVolume;
        case Measure::SigmaMin:
            return q.sigmaMin;
        case Measure::Isotropy:
            return q.isotropy;
        default:
            return 0.0;
    }
}

std::optional<double> holdingValue(const HoldingQuality& q, Measure m) {
    if (!q.feasible) return std::nullopt;
    if (m == Measure::KPerWeight) return q.kPerWeight;
    if (m == Measure::MaxForcePerWeight) return q.maxForcePerWeight;
    if (m == Measure::HoldingMargin) return q.margin;
    return std::nullopt;
}

MeasureSet measuresFor(Measure m) {
    MeasureSet s{false, false, false, false};
    s.epsilonL1 = m == Measure::EpsilonL1;
    s.epsilonLinf = m == Measure::EpsilonLinf;
    s.volume = m == Measure::GwsVolume;
    s.gramian = m == Measure::SigmaMin || m == Measure::Isotropy;
    return s;
}

}  // namespace trigrasp::quality
