#include "MeshLoadJob.h"

#include <QEventLoop>
#include <QFileInfo>
#include <QProgressDialog>
#include <QThread>
#include <QTimer>
#include <atomic>
#include <memory>

#include "document/CoreText.h"
#include "scene/MeshLoader.h"

namespace trigrasp::app {
namespace {

struct Shared {
    scene::MeshLoader loader;
    std::atomic<int> permille{0};  ///< progress written by the worker, read by the dialog
    scene::MeshLoadResult result;
    QString error;
};

}  // namespace

MeshLoadOutcome loadMeshInWorker(const QString& path, std::optional<double> scale,
                                 QWidget* parent) {
    auto shared = std::make_shared<Shared>();
    shared->loader.setProgressCallback(
        [raw = shared.get()](double fraction) { raw->permille.store(int(fraction * 1000.0)); });
    QThread* worker = QThread::create([shared, file = path.toStdString(), scale] {
        try {
            shared->result = scale ? shared->loader.load(file, *scale)
                                   : shared->loader.load(file, scene::Units::Auto);
        } catch (const scene::MeshLoadCancelled&) {
            // The user cancelled; the outcome says so.
        } catch (const std::exception& e) {
            shared->error = widgets::errorText(e);
        }
    });
    QObject::connect(worker, &QThread::finished, worker, &QObject::deleteLater);

    QEventLoop loop;
    bool cancelled = false;
    QObject::connect(worker, &QThread::finished, &loop, &QEventLoop::quit);
    std::unique_ptr<QProgressDialog> dialog;
    if (parent) {
        dialog = std::make_unique<QProgressDialog>(
            QObject::tr("Loading %1\u2026").arg(QFileInfo(path).fileName()), QObject::tr("Cancel"),
            0, 1000, parent);
        dialog->setWindowModality(Qt::WindowModal);
        dialog->setMinimumDuration(300);
        QObject::connect(dialog.get(), &QProgressDialog::canceled, &loop, [&] {
            cancelled = true;
            shared->loader.cancel();  // the worker stops at its next progress step
            loop.quit();
        });
        auto* poll = new QTimer(dialog.get());
        QObject::connect(
            poll, &QTimer::timeout, dialog.get(),
            [d = dialog.get(), raw = shared.get()] { d->setValue(raw->permille.load()); });
        poll->start(50);
    }
    worker->start();
    loop.exec();
    MeshLoadOutcome out;
    if (cancelled) {
        out.cancelled = true;
        out.error = QObject::tr("loading %1 was cancelled").arg(path);
        return out;
    }
    out.mesh = shared->result.mesh;
    out.error = shared->error;
    out.result = shared->result;
    return out;
}

}  // namespace trigrasp::app
