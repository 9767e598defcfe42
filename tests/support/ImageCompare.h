// Baseline-image comparison shared by the render tests.
#pragma once

#include <QImage>
#include <QString>

namespace trigrasp::test {

struct ImageDiff {
    bool sizeMatches = false;
    double differingFraction =
        1.0;  ///< pixels whose largest channel difference exceeds the threshold
    int largestDifference = 255;
};

ImageDiff compareImages(const QImage& actual, const QImage& expected, int channelThreshold);

/// Compares with baselines/NAME.png (tests/support/Baselines.h). A missing
/// baseline or a mismatch fails and writes NAME.actual.png to the build
/// directory's test-output/baselines; under ./dev baselines a baseline with
/// any changed pixel is rewritten instead. Returns an empty string on
/// success, otherwise the reason.
QString checkBaseline(const QImage& actual, const QString& name);

/// The tolerance, documented in tests/render/README.md.
constexpr int kChannelThreshold = 24;            ///< counts out of 255 per channel
constexpr double kMaxDifferingFraction = 0.004;  ///< of all pixels

}  // namespace trigrasp::test
