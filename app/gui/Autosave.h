// Autosave: a timer writes the open grasp to a recovery folder (the scene,
// atomically, plus the current pose and the file it belongs to). A clean
// exit removes it; after a crash the next start finds it and offers it back.
// One instance owns a folder at a time (a lock file in it): a second
// TriGrasp started while the first runs neither offers the first one's
// recovery as a crash's nor writes over it.
#pragma once

#include <QObject>
#include <QString>
#include <memory>

class QLockFile;

class QTimer;
class QUndoStack;

namespace trigrasp::widgets {
class GraspDocument;
}

namespace trigrasp::app {

class FileController;

class Autosave : public QObject {
    Q_OBJECT
public:
    Autosave(widgets::GraspDocument* doc, FileController* files, QString folder,
             QObject* parent = nullptr);
    ~Autosave() override;

    /// Whether this instance holds the folder's lock (else it writes,
    /// offers and removes nothing there).
    bool ownsFolder() const { return owner_; }

    static QString defaultFolder();        ///< under the user's application data folder
    void setIntervalSeconds(int seconds);  ///< 0 turns autosave off
    int intervalSeconds() const;

    bool writeNow(QString* error);  ///< whether or not anything changed; false when another
                                    ///< instance owns the folder
    bool hasRecovery() const;
    QString recoveredFrom() const;  ///< the file the recovery belongs to (may be empty)
    /// Loads the recovery into the document and marks it modified. False with a reason.
    bool recover(QString* error);
    void discard();  ///< removes the recovery files (clean exit, or the user declined)
    /// One autosave (the timer's): writes the grasp when it is modified, and
    /// removes the recovery this instance wrote once it is not (saved, or
    /// undone back to the file), so that a crash never offers work the user
    /// had undone.
    void tick();

private:
    QString scenePath() const;
    QString infoPath() const;

    widgets::GraspDocument* doc_;
    FileController* files_;
    QString folder_;
    QTimer* timer_;
    std::unique_ptr<QLockFile> lock_;
    bool owner_ = false;
    bool wrote_ = false;  ///< the recovery in the folder is this instance's
};

}  // namespace trigrasp::app
