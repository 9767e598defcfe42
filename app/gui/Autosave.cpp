#include "Autosave.h"

#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLockFile>
#include <QStandardPaths>
#include <QTimer>

#include "FileController.h"
#include "UndoCommands.h"
#include "document/CoreText.h"
#include "document/GraspDocument.h"
#include "panels/SolutionExport.h"
#include "scene/SceneIO.h"

namespace trigrasp::app {

Autosave::Autosave(widgets::GraspDocument* doc, FileController* files, QString folder,
                   QObject* parent)
    : QObject(parent),
      doc_(doc),
      files_(files),
      folder_(std::move(folder)),
      timer_(new QTimer(this)) {
    connect(timer_, &QTimer::timeout, this, &Autosave::tick);
    // A lock held by a process that is gone (a crash) is taken over: that is
    // the case recovery is for. Only a live holder keeps it.
    if (QDir().mkpath(folder_)) {
        lock_ = std::make_unique<QLockFile>(folder_ + "/recovery.lock");
        lock_->setStaleLockTime(0);
        owner_ = lock_->tryLock(0);
    }
}

Autosave::~Autosave() = default;

QString Autosave::defaultFolder() {
    return QStandardPaths::writableLocation(QStandardPaths::AppLocalDataLocation) + "/recovery";
}

void Autosave::setIntervalSeconds(int seconds) {
    if (seconds <= 0)
        timer_->stop();
    else
        timer_->start(seconds * 1000);
}

int Autosave::intervalSeconds() const { return timer_->isActive() ? timer_->interval() / 1000 : 0; }

QString Autosave::scenePath() const { return folder_ + "/recovery.trigrasp.json"; }
QString Autosave::infoPath() const { return folder_ + "/recovery-info.json"; }

void Autosave::tick() {
    if (!owner_) return;
    if (!files_->isModified()) {
        // Only its own: a crashed session's recovery may still be waiting for
        // the user's answer (the timer runs under that question too).
        if (wrote_) discard();
        return;
    }
    QString error;
    if (!writeNow(&error)) qWarning("autosave: %s", qPrintable(error));
}

bool Autosave::writeNow(QString* error) {
    if (!owner_) {
        if (error) *error = tr("another TriGrasp window keeps its recovery in %1").arg(folder_);
        return false;
    }
    if (!QDir().mkpath(folder_)) {
        if (error) *error = tr("cannot create the recovery folder %1").arg(folder_);
        return false;
    }
    try {
        scene::saveScene(files_->sceneFor(QString()), scenePath().toStdString());
    } catch (const std::exception& e) {
        if (error) *error = widgets::errorText(e);
        return false;
    }
    QJsonArray pose;
    const Eigen::Matrix4d m = doc_->worldFromObject().matrix();
    for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c) pose.append(m(r, c));
    const QJsonObject info{{"format", "trigrasp.recovery/1"},
                           {"source", files_->currentPath()},
                           {"placed_contacts", doc_->placedContacts()},
                           {"world_from_object", pose}};
    wrote_ = widgets::writeTextFile(infoPath(), QJsonDocument(info).toJson(), error);
    return wrote_;
}

bool Autosave::hasRecovery() const {
    return owner_ && QFile::exists(scenePath()) && QFile::exists(infoPath());
}

QString Autosave::recoveredFrom() const {
    QFile f(infoPath());
    if (!f.open(QIODevice::ReadOnly)) return {};
    return QJsonDocument::fromJson(f.readAll()).object().value("source").toString();
}

bool Autosave::recover(QString* error) {
    QFile f(infoPath());
    if (!f.open(QIODevice::ReadOnly)) {
        if (error) *error = tr("cannot read %1").arg(infoPath());
        return false;
    }
    const QJsonObject info = QJsonDocument::fromJson(f.readAll()).object();
    const QJsonArray pose = info.value("world_from_object").toArray();
    if (info.value("format").toString() != "trigrasp.recovery/1" || pose.size() != 16) {
        if (error)
            *error = tr("%1: expected a trigrasp.recovery/1 object with a 16-number pose")
                         .arg(infoPath());
        return false;
    }
    if (!files_->open(scenePath(), error, FileController::Remember::No)) return false;
    DocumentSnapshot s = capture(*doc_);
    for (int i = 0; i < 16; ++i) s.pose.matrix()(i / 4, i % 4) = pose[i].toDouble();
    s.placed = std::clamp(info.value("placed_contacts").toInt(3), 0, 3);
    restore(*doc_, s);
    files_->markRecovered(info.value("source").toString());
    return true;
}

void Autosave::discard() {
    if (!owner_) return;
    QFile::remove(scenePath());
    QFile::remove(infoPath());
}

}  // namespace trigrasp::app
