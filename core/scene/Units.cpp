#include "scene/Units.h"

namespace trigrasp::scene {

double unitScale(Units u) {
    switch (u) {
        case Units::Millimetre: return 0.001;
        case Units::Centimetre: return 0.01;
        case Units::Metre:
        case Units::Auto: return 1.0;
    }
    return 1.0;
}

std::string unitName(Units u) {
    switch (u) {
        case Units::Auto: return "auto";
        case Units::Millimetre: return "mm";
        case Units::Centimetre: return "cm";
        case Units::Metre: return "m";
    }
    return "auto";
}

std::optional<Units> parseUnits(const std::string& name) {
    for (Units u : {Units::Auto, Units::Millimetre, Units::Centimetre, Units::Metre})
        if (unitName(u) == name) return u;
    return std::nullopt;
}

Units guessUnits(double largestExtentFileUnits) {
    if (largestExtentFileUnits > 5.0) return Units::Millimetre;
    if (largestExtentFileUnits > 0.5) return Units::Centimetre;
    return Units::Metre;
}

}  // namespace trigrasp::scene
