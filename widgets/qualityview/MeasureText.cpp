#include "qualityview/MeasureText.h"

#include <QCoreApplication>
#include <QLocale>
#include <cmath>

namespace trigrasp::widgets {

QString measureTitle(quality::Measure m) {
    using quality::Measure;
    switch (m) {
        case Measure::EpsilonL1:
            return QCoreApplication::translate("QualityMeasures", "\u03b5 (L1)",
                                               "Ferrari-Canny epsilon, L1 form");
        case Measure::EpsilonLinf:
            return QCoreApplication::translate("QualityMeasures", "\u03b5 (L\u221e)",
                                               "Ferrari-Canny epsilon, L-infinity form");
        case Measure::GwsVolume:
            return QCoreApplication::translate("QualityMeasures", "GWS volume",
                                               "volume of the grasp wrench space");
        case Measure::SigmaMin:
            return QCoreApplication::translate("QualityMeasures", "\u03c3 min",
                                               "smallest singular value of the grasp matrix");
        case Measure::Isotropy:
            return QCoreApplication::translate("QualityMeasures", "Isotropy");
        case Measure::KPerWeight:
            return QCoreApplication::translate("QualityMeasures", "k* / weight",
                                               "the paper's squeeze per unit weight");
        case Measure::MaxForcePerWeight:
            return QCoreApplication::translate("QualityMeasures", "Largest force / weight",
                                               "largest final fingertip force per unit weight");
        case Measure::HoldingMargin:
            return QCoreApplication::translate(
                "QualityMeasures", "Holding margin",
                "factor by which the weight may grow and still be held");
    }
    return {};
}

QString measureHint(quality::Measure m) {
    return quality::smallerIsBetter(m)
               ? QCoreApplication::translate("QualityMeasures", "Smaller is better.")
               : QCoreApplication::translate("QualityMeasures", "Larger is better.");
}

QString formatMeasure(std::optional<double> value) {
    if (!value || !std::isfinite(*value)) return QStringLiteral("\u2014");
    return QLocale().toString(*value, 'g', 4);
}

}  // namespace trigrasp::widgets
