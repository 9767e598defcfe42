#include "scene/Units.h"

namespace trigrasp::scene {

double unitScale(Units u) {
    switch (u) {
        case Units::Millimetre:
            return 0.001;
        case Units::Centimetre:
            return 0.01;
        case Units::Inch:
            return 0.0254;
        case Units::Metre:
        case Units::Auto:
            return 1.0;
    }
    return 1.0;
}

std::string unitName(Units u) {
    switch (u) {
        case Units::Auto:
            return "auto";
        case Units::Millimetre:
            return "mm";
        case Units::Centimetre:
            return "cm";
        case Units::Metre:
            return "m";
        case Units::Inch:
            return "in";
    }
    return "auto";
}

std::optional<Units> parseUnits(const std::string& name) {
    if (name == unitName(Units::Auto)) return Units::Auto;
    for (Units u : kNamedUnits)
        if (unitName(u) == name) return u;
    return std::nullopt;
}

std::optional<Units> unitsOfScale(double scale) {
    for (Units u : kNamedUnits)
        if (unitScale(u) == scale) return u;
    return std::nullopt;
}

Units guessUnits(double largestExtentFileUnits) {
    if (largestExtentFileUnits > 5.0) return Units::Millimetre;
    if (largestExtentFileUnits > 0.5) return Units::Centimetre;
    return Units::Metre;
}

}  // namespace trigrasp::scene
