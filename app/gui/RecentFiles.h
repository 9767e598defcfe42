// The recently opened files, newest first, kept in QSettings.
#pragma once

#include <QObject>
#include <QStringList>

class QMenu;

namespace trigrasp::app {

class RecentFiles : public QObject {
    Q_OBJECT
public:
    explicit RecentFiles(QObject* parent = nullptr);

    QStringList files() const;
    void add(const QString& path);
    /// Fills MENU with one action per file (and a Clear entry).
    void fill(QMenu* menu);

signals:
    void openRequested(const QString& path);

private:
    static constexpr int kMax = 8;
};

}  // namespace trigrasp::app
