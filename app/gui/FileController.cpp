#include "FileController.h"

#include "MeshLoadJob.h"
#include "RecentFiles.h"
#include "document/GraspDocument.h"
#include "scene/SceneIO.h"

#include <QDir>
#include <QFileInfo>
#include <QUndoStack>

namespace trigrasp::app {

FileController::FileController(widgets::GraspDocument* doc, QUndoStack* stack, QWidget* dialogParent,
                               QObject* parent)
    : QObject(parent), doc_(doc), stack_(stack), dialogParent_(dialogParent), recent_(new RecentFiles(this)) {
    if (!doc_->path().isEmpty()) {
        currentPath_ = QFileInfo(doc_->path()).absoluteFilePath();
        meshPath_ = QFileInfo(QString::fromStdString(scene::resolveMeshPath(doc_->scene(), doc_->path().toStdString())))
                        .absoluteFilePath();
    }
    connect(stack_, &QUndoStack::cleanChanged, this, &FileController::fileChanged);
}

bool FileController::isScenePath(const QString& path) {
    return path.endsWith(QLatin1String(".trigrasp.json"), Qt::CaseInsensitive) ||
           path.endsWith(QLatin1String(".json"), Qt::CaseInsensitive);
}

bool FileController::isModified() const { return recovered_ || !stack_->isClean(); }

bool FileController::open(const QString& path, QString* error) {
    const bool ok = isScenePath(path) ? openScene(path, error) : openMesh(path, error);
    if (!ok) return false;
    recovered_ = false;
    stack_->clear();
    recent_->add(path);
    emit fileChanged();
    return true;
}

bool FileController::openScene(const QString& path, QString* error) {
    scene::Scene s;
    try {
        s = scene::loadScene(path.toStdString());
    } catch (const std::exception& e) {
        if (error) *error = QString::fromStdString(e.what());
        return false;
    }
    const QString mesh = QString::fromStdString(scene::resolveMeshPath(s, path.toStdString()));
    const MeshLoadOutcome loaded = loadMeshInWorker(mesh, s.object.unitScale, dialogParent_);
    if (!loaded.mesh) {
        if (error) *error = loaded.cancelled ? QString() : loaded.error;
        return false;
    }
    doc_->setScene(s, loaded.mesh, path);
    currentPath_ = QFileInfo(path).absoluteFilePath();
    meshPath_ = QFileInfo(mesh).absoluteFilePath();
    return true;
}

bool FileController::openMesh(const QString& path, QString* error) {
    MeshLoadOutcome loaded = loadMeshInWorker(path, 1.0, dialogParent_);
    double scale = 1.0;
    // Files in millimetres are the common case for CAD exports: larger than 5 m means millimetres.
    if (loaded.mesh && loaded.mesh->diagonal() > 5.0) {
        scale = 0.001;
        loaded = loadMeshInWorker(path, scale, dialogParent_);
    }
    if (!loaded.mesh) {
        if (error) *error = loaded.cancelled ? QString() : loaded.error;
        return false;
    }
    scene::Scene s;
    s.object.meshPath = QFileInfo(path).absoluteFilePath().toStdString();
    s.object.unitScale = scale;
    s.object.massKg = 0.3;
    doc_->setScene(s, loaded.mesh, QString());
    doc_->clearContacts();
    currentPath_.clear();
    meshPath_ = QFileInfo(path).absoluteFilePath();
    return true;
}

scene::Scene FileController::sceneFor(const QString& target) const {
    scene::Scene s = doc_->scene();
    if (!meshPath_.isEmpty()) {
        const QString rel = target.isEmpty() ? meshPath_
                                             : QFileInfo(target).absoluteDir().relativeFilePath(meshPath_);
        s.object.meshPath = rel.toStdString();
    }
    return s;
}

bool FileController::save(const QString& path, QString* error) {
    try {
        scene::saveScene(sceneFor(path), path.toStdString());
    } catch (const std::exception& e) {
        if (error) *error = QString::fromStdString(e.what());
        return false;
    }
    currentPath_ = QFileInfo(path).absoluteFilePath();
    recovered_ = false;
    stack_->setClean();
    recent_->add(path);
    emit fileChanged();
    return true;
}

void FileController::markRecovered(const QString& original) {
    currentPath_ = original;
    recovered_ = true;
    emit fileChanged();
}

}  // namespace trigrasp::app
