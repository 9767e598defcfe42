#include "hw/link/LinkThread.h"

#include "hw/link/LinkWorker.h"
#include "hw/link/SessionBackend.h"

namespace trigrasp::hw {

static_assert(TripleBuffer<HandSnapshot>::lockFree(), "the handoff must not take a lock");

LinkThread::LinkThread(QObject* parent) : QObject(parent) {
    thread_.setObjectName(QStringLiteral("hand link"));
    worker_ = new LinkWorker(*this);
    worker_->moveToThread(&thread_);
    // Qt asks the system for this priority (on Linux a no-op under the default
    // policy); init() then tries SCHED_FIFO and says what it got when a link opens.
    thread_.start(QThread::TimeCriticalPriority);
    QMetaObject::invokeMethod(
        worker_, [w = worker_] { w->init(); }, Qt::QueuedConnection);
}

LinkThread::~LinkThread() {
    // At exit only: the ESTOP (when commanding) must be out before the port closes.
    QMetaObject::invokeMethod(
        worker_, [w = worker_] { w->shutdown(); }, Qt::BlockingQueuedConnection);
    thread_.quit();
    thread_.wait();
    delete worker_;
}

void LinkThread::setSource(std::shared_ptr<TeleopLoop> loop) {
    QMetaObject::invokeMethod(
        worker_, [w = worker_, loop = std::move(loop)] { w->setSource(loop); },
        Qt::QueuedConnection);
}

void LinkThread::open(const SessionConfig& config) {
    open([config](CommandSource& source, const TeleopLoop&) -> std::unique_ptr<LinkBackend> {
        return std::make_unique<SessionBackend>(source, config);
    });
}

void LinkThread::open(LinkBackendFactory makeBackend) {
    QMetaObject::invokeMethod(
        worker_, [w = worker_, f = std::move(makeBackend)] { w->open(f); }, Qt::QueuedConnection);
}

void LinkThread::close() {
    QMetaObject::invokeMethod(
        worker_, [w = worker_] { w->close(); }, Qt::QueuedConnection);
}

void LinkThread::stream() {
    QMetaObject::invokeMethod(
        worker_, [w = worker_] { w->stream(); }, Qt::QueuedConnection);
}

void LinkThread::emergencyStop() {
    QMetaObject::invokeMethod(
        worker_, [w = worker_] { w->emergencyStop(); }, Qt::QueuedConnection);
}

void LinkThread::setInput(TeleopMode mode, const Eigen::Isometry3d& driven) {
    LinkInput& in = inputs_.back();
    in.serial = ++inputSerial_;
    in.mode = mode;
    in.hasDriven = true;
    Eigen::Map<Eigen::Matrix4d>(in.driven.data()) = driven.matrix();
    inputs_.publish();
}

}  // namespace trigrasp::hw
