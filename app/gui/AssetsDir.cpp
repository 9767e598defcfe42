#include "AssetsDir.h"

#include <QCoreApplication>
#include <QDir>
#include <QFileInfo>

namespace trigrasp::app {

QString assetsDir() {
    const QString bin = QCoreApplication::applicationDirPath();
    const QStringList candidates{
        bin + "/../../assets",
        bin + "/../assets",
        bin + "/../share/trigrasp/assets",
#ifdef TRIGRASP_ASSETS_DIR
        QStringLiteral(TRIGRASP_ASSETS_DIR),
#endif
    };
    for (const QString& c : candidates)
        if (QDir(c).exists("scenes")) return QDir(c).canonicalPath();
    return {};
}

QStringList exampleScenes() {
    const QString root = assetsDir();
    if (root.isEmpty()) return {};
    const QDir dir(root + "/scenes");
    QStringList out;
    for (const QString& name : dir.entryList({"*.trigrasp.json"}, QDir::Files, QDir::Name))
        out << dir.absoluteFilePath(name);
    return out;
}

bool isExampleScene(const QString& path) {
    const QString root = assetsDir();
    if (root.isEmpty() || path.isEmpty()) return false;
    const QString scenes = QFileInfo(root + "/scenes").canonicalFilePath();
    return !scenes.isEmpty() &&
           QFileInfo(QFileInfo(path).absolutePath()).canonicalFilePath() == scenes;
}

}  // namespace trigrasp::app
