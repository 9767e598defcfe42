// The quality map's numbers (docs/quality.md, "In the window"): with two
// contacts fixed, the measure the third would give at each surface sample,
// and the colours they are drawn in. No widgets: the map controller runs it
// on a worker thread, the frame bench and the tests call it directly.
#pragma once

#include <array>
#include <memory>
#include <vector>

#include "quality/Measure.h"
#include "quality/SurfaceSamples.h"
#include "quality/WrenchSpace.h"

namespace trigrasp::widgets {

/// The measures the map can show: the wrench-space ones (the paper's need
/// the tracker's pipeline per sample).
inline constexpr std::array<quality::Measure, 5> kMapMeasures{
    quality::Measure::EpsilonL1, quality::Measure::EpsilonLinf, quality::Measure::GwsVolume,
    quality::Measure::SigmaMin, quality::Measure::Isotropy};

struct QualityMapInput {
    std::shared_ptr<const std::vector<quality::SurfacePoint>> samples;  ///< object frame
    quality::WrenchGrasp grasp;  ///< the contacts; contact FINGER is replaced by each sample
    int finger = 0;              ///< 0..2: the dragged contact
    quality::Measure measure = quality::Measure::SigmaMin;
};

struct QualityMapValues {
    std::vector<double> values;    ///< per sample; NaN where the grasp cannot be evaluated
    double low = 0.0, high = 0.0;  ///< the finite values' range (equal when all are)
};

/// The measure of INPUT's grasp with contact FINGER at sample I (the
/// value the map shows there); NaN when the grasp cannot be evaluated.
double mapValueAt(const QualityMapInput& input, std::size_t i, quality::WrenchSpace& space);

/// Computes the map on THREADS threads (the caller's and THREADS - 1 more),
/// each with its own evaluator; allocation only for the result.
class QualityMapComputer {
public:
    explicit QualityMapComputer(int threads);
    int threads() const { return int(spaces_.size()); }
    QualityMapValues compute(const QualityMapInput& input);

private:
    std::vector<quality::WrenchSpace> spaces_;
};

/// The colour of VALUE on the map's scale from LOW (dark blue) to HIGH
/// (yellow), through teal and green (viridis-like, readable in grey too);
/// grey for NaN. r g b in 0..1.
std::array<float, 3> mapColor(double value, double low, double high);

/// Splats for the renderer: per sample x y z (moved OFFSET metres off the
/// surface, outward) and the colour of its value.
std::shared_ptr<const std::vector<float>> mapPoints(const std::vector<quality::SurfacePoint>& s,
                                                    const QualityMapValues& v, double offset);

}  // namespace trigrasp::widgets
