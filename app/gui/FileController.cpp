#include "FileController.h"

#include <QDir>
#include <QFileInfo>
#include <QLocale>
#include <QUndoStack>

#include "MeshLoadJob.h"
#include "RecentFiles.h"
#include "document/CoreText.h"
#include "document/GraspDocument.h"
#include "scene/SceneIO.h"

namespace trigrasp::app {

FileController::FileController(widgets::GraspDocument* doc, QUndoStack* stack,
                               QWidget* dialogParent, QObject* parent)
    : QObject(parent),
      doc_(doc),
      stack_(stack),
      dialogParent_(dialogParent),
      recent_(new RecentFiles(this)) {
    if (!doc_->path().isEmpty()) {
        currentPath_ = QFileInfo(doc_->path()).absoluteFilePath();
        meshPath_ = QFileInfo(QString::fromStdString(scene::resolveMeshPath(
                                  doc_->scene(), doc_->path().toStdString())))
                        .absoluteFilePath();
        handPath_ = absoluteHandPath(doc_->scene(), doc_->path());
    }
    if (stack_) connect(stack_, &QUndoStack::cleanChanged, this, &FileController::fileChanged);
}

bool FileController::isScenePath(const QString& path) {
    return path.endsWith(QLatin1String(".trigrasp.json"), Qt::CaseInsensitive) ||
           path.endsWith(QLatin1String(".json"), Qt::CaseInsensitive);
}

bool FileController::isModified() const { return recovered_ || (stack_ && !stack_->isClean()); }

bool FileController::open(const QString& path, QString* error, Remember remember) {
    unitGuess_.clear();
    warnings_.clear();
    const bool ok = isScenePath(path) ? openScene(path, error) : openMesh(path, error);
    if (!ok) return false;
    recovered_ = false;
    if (stack_) stack_->clear();
    if (remember == Remember::Yes) recent_->add(path);
    emit fileChanged();
    return true;
}

bool FileController::openScene(const QString& path, QString* error) {
    scene::Scene s;
    try {
        s = scene::loadScene(path.toStdString());
    } catch (const std::exception& e) {
        if (error) *error = widgets::errorText(e);
        return false;
    }
    const QString mesh = QString::fromStdString(scene::resolveMeshPath(s, path.toStdString()));
    const MeshLoadOutcome loaded = loadMeshInWorker(mesh, s.object.unitScale, dialogParent_);
    if (!loaded.mesh) {
        // named by its field, as trigrasp-cli does (scene::loadSceneMesh)
        if (error)
            *error = loaded.cancelled ? QString() : QStringLiteral("object.mesh: ") + loaded.error;
        return false;
    }
    doc_->setScene(s, loaded.mesh, path);
    warnings_ = doc_->openWarnings(loaded.result);
    currentPath_ = QFileInfo(path).absoluteFilePath();
    meshPath_ = QFileInfo(mesh).absoluteFilePath();
    handPath_ = absoluteHandPath(s, path);
    return true;
}

bool FileController::openMesh(const QString& path, QString* error) {
    // The unit guessed from the size, as trigrasp --mesh and trigrasp-cli mesh do.
    const MeshLoadOutcome loaded = loadMeshInWorker(path, std::nullopt, dialogParent_);
    if (!loaded.mesh) {
        if (error) *error = loaded.cancelled ? QString() : loaded.error;
        return false;
    }
    const QString placement = doc_->openMesh(path, loaded.mesh, loaded.result.scale);
    //: %1 a unit (mm, cm, m), %2 the object's largest side in the file's own units
    unitGuess_ = tr("units: %1, guessed from the size (%2 units across)")
                     .arg(QString::fromStdString(scene::unitName(loaded.result.units)),
                          QLocale().toString(loaded.result.fileExtent, 'g', 4));
    warnings_ = doc_->openWarnings(loaded.result);
    if (!placement.isEmpty()) warnings_ << placement;
    currentPath_.clear();
    meshPath_ = QFileInfo(path).absoluteFilePath();
    handPath_.clear();
    return true;
}

QString FileController::absoluteHandPath(const scene::Scene& s, const QString& scenePath) {
    if (!s.hand) return {};
    return QFileInfo(QString::fromStdString(scene::resolveHandPath(s, scenePath.toStdString())))
        .absoluteFilePath();
}

scene::Scene FileController::sceneFor(const QString& target) const {
    scene::Scene s = doc_->scene();
    if (!meshPath_.isEmpty()) {
        const QString rel = target.isEmpty()
                                ? meshPath_
                                : QFileInfo(target).absoluteDir().relativeFilePath(meshPath_);
        s.object.meshPath = rel.toStdString();
    }
    if (s.hand &&
        !handPath_.isEmpty())  // the hand file stays the same file wherever the scene goes
        s.hand->filePath =
            (target.isEmpty() ? handPath_
                              : QFileInfo(target).absoluteDir().relativeFilePath(handPath_))
                .toStdString();
    if (camera_) s.camera = camera_();
    return s;
}

bool FileController::save(const QString& path, QString* error) {
    try {
        scene::saveScene(sceneFor(path), path.toStdString());
    } catch (const std::exception& e) {
        if (error) *error = widgets::errorText(e);
        return false;
    }
    currentPath_ = QFileInfo(path).absoluteFilePath();
    recovered_ = false;
    if (stack_) stack_->setClean();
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
