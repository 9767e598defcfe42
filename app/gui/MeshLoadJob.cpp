#include "MeshLoadJob.h"

#include "scene/MeshLoader.h"

#include <QEventLoop>
#include <QFileInfo>
#include <QProgressDialog>
#include <QThread>
#include <memory>

namespace trigrasp::app {
namespace {

struct Shared {
    scene::MeshPtr mesh;
    QString error;
};

}  // namespace

MeshLoadOutcome loadMeshInWorker(const QString& path, double scale, QWidget* parent) {
    auto shared = std::make_shared<Shared>();
    QThread* worker = QThread::create([shared, file = path.toStdString(), scale] {
        try {
            shared->mesh = scene::loadMesh(file, scale).mesh;
        } catch (const std::exception& e) {
            shared->error = QString::fromStdString(e.what());
        }
    });
    QObject::connect(worker, &QThread::finished, worker, &QObject::deleteLater);

    QEventLoop loop;
    bool cancelled = false;
    QObject::connect(worker, &QThread::finished, &loop, &QEventLoop::quit);
    std::unique_ptr<QProgressDialog> dialog;
    if (parent) {
        dialog = std::make_unique<QProgressDialog>(
            QObject::tr("Loading %1\u2026").arg(QFileInfo(path).fileName()), QObject::tr("Cancel"), 0, 0, parent);
        dialog->setWindowModality(Qt::WindowModal);
        dialog->setMinimumDuration(300);
        QObject::connect(dialog.get(), &QProgressDialog::canceled, &loop, [&] {
            cancelled = true;
            loop.quit();
        });
    }
    worker->start();
    loop.exec();
    if (cancelled) return {nullptr, true, QObject::tr("loading %1 was cancelled").arg(path)};
    return {shared->mesh, false, shared->error};
}

}  // namespace trigrasp::app
