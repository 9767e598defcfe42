// Where the example scenes are: next to the build tree (bin/../../assets),
// an installed share/trigrasp/assets, or the source tree.
#pragma once

#include <QString>
#include <QStringList>

namespace trigrasp::app {

QString assetsDir();          ///< empty when none is found
QStringList exampleScenes();  ///< absolute paths of assets/scenes/*.trigrasp.json, sorted
/// Whether PATH is one of the bundled example scenes (saved elsewhere, never over)
bool isExampleScene(const QString& path);

}  // namespace trigrasp::app
