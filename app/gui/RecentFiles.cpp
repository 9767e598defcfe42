#include "RecentFiles.h"

#include <QDir>
#include <QFileInfo>
#include <QMenu>
#include <QSettings>

namespace trigrasp::app {

RecentFiles::RecentFiles(QObject* parent) : QObject(parent) {}

QStringList RecentFiles::files() const { return QSettings().value("recentFiles").toStringList(); }

void RecentFiles::add(const QString& path) {
    const QString absolute = QFileInfo(path).absoluteFilePath();
    QStringList list = files();
    list.removeAll(absolute);
    list.prepend(absolute);
    while (list.size() > kMax) list.removeLast();
    QSettings().setValue("recentFiles", list);
}

void RecentFiles::fill(QMenu* menu) {
    menu->clear();
    const QStringList list = files();
    for (int i = 0; i < list.size(); ++i) {
        const QString path = list[i];
        QAction* a = menu->addAction(tr("&%1 %2").arg(i + 1).arg(QDir::toNativeSeparators(path)),
                                     this, [this, path] { emit openRequested(path); });
        a->setEnabled(QFileInfo::exists(path));
    }
    if (list.isEmpty()) menu->addAction(tr("No recent files"))->setEnabled(false);
    menu->addSeparator();
    menu->addAction(tr("Clear the list"), this, [] { QSettings().remove("recentFiles"); });
}

}  // namespace trigrasp::app
