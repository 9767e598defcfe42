#include "ImageCompare.h"

#include <QDir>
#include <QFileInfo>
#include <algorithm>
#include <cstdlib>

#include "Baselines.h"

namespace trigrasp::test {

ImageDiff compareImages(const QImage& actualIn, const QImage& expectedIn, int threshold) {
    ImageDiff d;
    if (actualIn.size() != expectedIn.size()) return d;
    d.sizeMatches = true;
    const QImage a = actualIn.convertToFormat(QImage::Format_RGB32);
    const QImage e = expectedIn.convertToFormat(QImage::Format_RGB32);
    long differing = 0;
    d.largestDifference = 0;
    for (int y = 0; y < a.height(); ++y) {
        const auto* pa = reinterpret_cast<const QRgb*>(a.constScanLine(y));
        const auto* pe = reinterpret_cast<const QRgb*>(e.constScanLine(y));
        for (int x = 0; x < a.width(); ++x) {
            const int diff = std::max({std::abs(qRed(pa[x]) - qRed(pe[x])),
                                       std::abs(qGreen(pa[x]) - qGreen(pe[x])),
                                       std::abs(qBlue(pa[x]) - qBlue(pe[x]))});
            d.largestDifference = std::max(d.largestDifference, diff);
            if (diff > threshold) ++differing;
        }
    }
    d.differingFraction = double(differing) / (double(a.width()) * a.height());
    return d;
}

QString checkBaseline(const QImage& actual, const QString& name) {
    const QString path = baselineDir() + "/" + name + ".png";
    const bool exists = QFileInfo::exists(path);
    const QImage expected = exists ? QImage(path) : QImage();
    if (updatingBaselines()) {
        // Rewritten only when a pixel changed, so that an unchanged picture
        // keeps its file and git status lists only what changed.
        const ImageDiff exact = compareImages(actual, expected, 0);
        if (exists && exact.sizeMatches && exact.differingFraction == 0.0) return {};
        QDir().mkpath(baselineDir());
        if (!actual.save(path)) return QStringLiteral("cannot write %1").arg(path);
        std::fprintf(stderr, "updated baseline %s\n", qPrintable(path));
        return {};
    }
    const QString actualPath = outputDir() + "/" + name + ".actual.png";
    QDir().mkpath(outputDir());
    if (!exists) {
        actual.save(actualPath);
        return QStringLiteral(
                   "no baseline %1 (the current image is in %2): run ./dev baselines, review and "
                   "commit it")
            .arg(path, actualPath);
    }
    const ImageDiff d = compareImages(actual, expected, kChannelThreshold);
    if (d.sizeMatches && d.differingFraction <= kMaxDifferingFraction) {
        const ImageDiff exact = compareImages(actual, expected, 0);
        qInfo(
            "baseline %s: %.3f%% of pixels differ by more than %d (allowed %.3f%%), %.3f%% differ "
            "at all, "
            "largest difference %d",
            qPrintable(name), d.differingFraction * 100, kChannelThreshold,
            kMaxDifferingFraction * 100, exact.differingFraction * 100, exact.largestDifference);
        return {};
    }
    actual.save(actualPath);
    if (!d.sizeMatches)
        return QStringLiteral("size %1x%2 differs from the baseline's %3x%4 (actual in %5)")
            .arg(actual.width())
            .arg(actual.height())
            .arg(expected.width())
            .arg(expected.height())
            .arg(actualPath);
    return QStringLiteral(
               "%1% of pixels differ by more than %2 (allowed %3%), largest difference %4; actual "
               "in %5")
        .arg(d.differingFraction * 100, 0, 'f', 3)
        .arg(kChannelThreshold)
        .arg(kMaxDifferingFraction * 100, 0, 'f', 3)
        .arg(d.largestDifference)
        .arg(actualPath);
}

}  // namespace trigrasp::test
