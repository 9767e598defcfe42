#include "MeshLoadJob.h"

#include "scene/MeshLoader.h"

#include <QEventLoop>
#include <QFileInfo>
#include <QProgressDialog>
#include <QThread>
#include <QTimer>
#include <atomic>
#include <memory>

namespace trigrasp::app {
namespace {

struct Shared {
    scene::MeshLoader loader;
    std::atomic<int> permille{0};  ///< progress written by the worker, read by the dialog
    scene::MeshPtr mesh;
    QString error;
};

}  // namespace

MeshLoadOutcome loadMeshInWorker(const QString& path, double scale, QWidget* parent) {
    auto shared = std::make_shared<Shared>();
    shared->loader.setProgressCallback(
        [raw = shared.get()](double fraction) { raw->permille.store(int(fraction * 1000.0)); });
    QThread* worker = QThread::create([shared, file = path.toStdString(), scale] {
        try {
            shared->mesh = shared->loader.load(file, scale).mesh;
        } catch (const scene::MeshLoadCancelled&) {
            // The user cancelled; the outcome says so.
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
            QObject::tr("Loading %1\u2026").arg(QFileInfo(path).fileName()), QObject::tr("Cancel"), 0, 1000, parent);
        dialog->setWindowModality(Qt::WindowModal);
        dialog->setMinimumDuration(300);
        QObject::connect(dialog.get(), &QProgressDialog::canceled, &loop, [&] {
            cancelled = true;
            shared->loader.cancel();  // the worker stops at its next progress step
            loop.quit();
        });
        auto* poll = new QTimer(dialog.get());
        QObject::connect(poll, &QTimer::timeout, dialog.get(),
                         [d = dialog.get(), raw = shared.get()] { d->setValue(raw->permille.load()); });
        poll->start(50);
    }
    worker->start();
    loop.exec();
    if (cancelled) return {nullptr, true, QObject::tr("loading %1 was cancelled").arg(path)};
    return {shared->mesh, false, shared->error};
}

}  // namespace trigrasp::app
