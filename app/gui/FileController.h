// Opening and saving: scenes (*.trigrasp.json) and bare meshes, the mesh
// loaded on a worker thread; the current file, the modified state (the undo
// stack's clean state) and the recent-files list. The one way a file is
// opened: trigrasp's command line, File > Open, drag and drop, Open Recent
// and the recovery of autosaved work all come here, and all get the same
// warnings (GraspDocument::openWarnings).
#pragma once

#include <QObject>
#include <QString>
#include <QStringList>
#include <functional>

#include "scene/Scene.h"

class QUndoStack;
class QWidget;

namespace trigrasp::widgets {
class GraspDocument;
}

namespace trigrasp::app {

class RecentFiles;

class FileController : public QObject {
    Q_OBJECT
public:
    /// STACK may be null (trigrasp's start, before the window: nothing to
    /// undo yet); DIALOG_PARENT too (no progress dialog).
    FileController(widgets::GraspDocument* doc, QUndoStack* stack, QWidget* dialogParent,
                   QObject* parent = nullptr);

    enum class Remember { Yes, No };
    /// A scene or a mesh, by extension. False with the reason in *error
    /// (empty when cancelled). Remember::No keeps it out of Open Recent (a
    /// recovery file, removed at the next save).
    bool open(const QString& path, QString* error, Remember remember = Remember::Yes);
    /// The unit the last open guessed for a bare mesh ("units: cm, guessed
    /// from the size (4 units across)"); empty for a scene, which has its own.
    QString lastUnitGuess() const { return unitGuess_; }
    /// What the last open found wrong: the mesh loader's warnings (an open
    /// surface, dropped triangles), a failed automatic placement.
    QStringList lastOpenWarnings() const { return warnings_; }
    bool save(const QString& path, QString* error);
    /// The current scene with its mesh path made relative to TARGET's folder
    /// (absolute when TARGET is empty), and the camera source's view.
    scene::Scene sceneFor(const QString& target) const;
    /// Where sceneFor takes the camera from (the window's view); without one
    /// the scene keeps the camera it was opened with.
    void setCameraSource(std::function<scene::CameraDesc()> source) { camera_ = std::move(source); }

    QString currentPath() const { return currentPath_; }  ///< the scene file, empty when untitled
    QString meshPath() const { return meshPath_; }        ///< absolute
    bool isModified() const;
    /// After a recovery: the document shows unsaved work that belongs to ORIGINAL (may be empty).
    void markRecovered(const QString& original);
    RecentFiles* recent() const { return recent_; }
    static bool isScenePath(const QString& path);
    /// The scene's hand file as an absolute path; empty without a hand.
    static QString absoluteHandPath(const scene::Scene& s, const QString& scenePath);

signals:
    void fileChanged();  ///< current path or modified state changed

private:
    bool openScene(const QString& path, QString* error);
    bool openMesh(const QString& path, QString* error);

    widgets::GraspDocument* doc_;
    QUndoStack* stack_;
    QWidget* dialogParent_;
    RecentFiles* recent_;
    QString currentPath_;
    QString meshPath_;
    QString handPath_;  ///< absolute; empty without a hand
    bool recovered_ = false;
    std::function<scene::CameraDesc()> camera_;
    QString unitGuess_;
    QStringList warnings_;
};

}  // namespace trigrasp::app
