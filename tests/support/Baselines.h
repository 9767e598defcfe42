// Where baselines and test outputs live, and the update mode of ./dev baselines.
// Baselines are committed in the source tree; a test writes them only when
// TRIGRASP_UPDATE_BASELINES=1 (./dev baselines). Everything else a test
// writes (the actual image of a failed comparison) goes to the build directory.
#pragma once

#include <QString>
#include <QStringList>

namespace trigrasp::test {

/// tests/render/baselines in the source tree.
QString baselineDir();
/// build/test-output/baselines: actual images and texts of failed comparisons.
QString outputDir();
/// True under ./dev baselines (TRIGRASP_UPDATE_BASELINES=1): a baseline that
/// differs is rewritten instead of failing the test.
bool updatingBaselines();

/// The differences between two text listings ("path<TAB>text" lines): for
/// each path whose text changed, came or went, the path and both strings.
QStringList textDifferences(const QStringList& expected, const QStringList& actual);

/// Compares LINES with baselines/NAME.texts.txt, one "path<TAB>text" per line
/// (see WidgetTexts.h). Returns an empty string on success, otherwise every
/// difference: the widget's path and both strings. Updating, writes the file
/// when it differs. A mismatch writes NAME.texts.actual.txt to outputDir().
QString checkTextBaseline(const QStringList& lines, const QString& name);

}  // namespace trigrasp::test
