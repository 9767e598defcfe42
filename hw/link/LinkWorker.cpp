#include "hw/link/LinkWorker.h"

#include "hw/link/Clock.h"
#include "widgets/document/CoreText.h"

namespace trigrasp::hw {

void InputSource::setLoop(std::shared_ptr<TeleopLoop> loop) {
    loop_ = std::move(loop);
    inputs_.take();
    if (loop_ && inputs_.front().serial > 0) useInput();  // the mode and drag as they stand
}

void InputSource::applyInput() {
    if (inputs_.take()) useInput();
}

void InputSource::useInput() {
    const LinkInput& in = inputs_.front();
    loop_->setMode(in.mode);
    if (!in.hasDriven) return;
    Eigen::Isometry3d driven;
    driven.matrix() = Eigen::Map<const Eigen::Matrix4d>(in.driven.data());
    loop_->setDrivenDisplacement(driven);
}

Floats9 InputSource::approachTargets() const { return loop_->approachTargets(); }

void InputSource::onConnected(const std::array<float, 3>& handMaxForceN) {
    loop_->onConnected(handMaxForceN);
}

void InputSource::onApproach() {
    applyInput();
    loop_->onApproach();
}

QString InputSource::onSettled(const Telemetry& t) {
    applyInput();
    return loop_->onSettled(t);
}

void InputSource::beginSettle(const Telemetry& t) {
    applyInput();
    loop_->beginSettle(t);
}

bool InputSource::settleReady() { return loop_->settleReady(); }

QString InputSource::finishSettle() {
    applyInput();
    return loop_->finishSettle();
}

Verdict InputSource::compute(const Telemetry& t, Command& out) {
    applyInput();
    return loop_->compute(t, out);
}

QString InputSource::explain(const Verdict& v) const { return loop_->explain(v); }

LinkWorker::LinkWorker(LinkThread& owner) : owner_(owner), source_(owner.inputs_) {}

LinkWorker::~LinkWorker() = default;

void LinkWorker::init() {
    priority_ = raiseThreadPriority(kFifoPriority);
    timer_ = new QTimer(this);
    timer_->setTimerType(Qt::PreciseTimer);
    connect(timer_, &QTimer::timeout, this, &LinkWorker::publish);
    timer_->start(kPublishMs);
    publish();
}

void LinkWorker::setSource(std::shared_ptr<TeleopLoop> loop) {
    const bool wasOpen = backend_ != nullptr;
    backend_.reset();  // the hand stopped first
    source_.setLoop(std::move(loop));
    publish();
    if (wasOpen) emit owner_.closed();
}

void LinkWorker::sayPriority() {
    switch (priority_.kind) {
        case PriorityResult::Fifo:
            emit owner_.notice(
                NoticeLevel::Info,
                LinkThread::tr(
                    "the link runs on its own thread at real-time priority (SCHED_FIFO %1)")
                    .arg(priority_.value));
            break;
        case PriorityResult::Nice:
            emit owner_.notice(
                NoticeLevel::Info,
                //: nice: the Linux scheduling weight; lower is more CPU time.
                LinkThread::tr(
                    "the link runs on its own thread at nice %1 (no real-time priority: %2)")
                    .arg(priority_.value)
                    .arg(priority_.failure));
            break;
        case PriorityResult::Normal:
            emit owner_.notice(
                NoticeLevel::Warning,
                LinkThread::tr("the link runs on its own thread at normal priority: the system "
                               "allows no higher one (%1)")
                    .arg(priority_.failure));
            break;
    }
}

void LinkWorker::open(const LinkBackendFactory& makeBackend) {
    backend_.reset();
    const TeleopLoop* loop = source_.loop();
    if (!loop) {
        emit owner_.closed();
        return;
    }
    sayPriority();
    try {
        backend_ = makeBackend(source_, *loop);
    } catch (const std::exception& e) {
        emit owner_.notice(NoticeLevel::Error, widgets::errorText(e));
    }
    if (!backend_) {
        publish();
        emit owner_.closed();
        return;
    }
    connect(backend_.get(), &LinkBackend::notice, &owner_, &LinkThread::notice);  // queued
    connect(backend_.get(), &LinkBackend::stateChanged, this, &LinkWorker::onState);
    connect(backend_.get(), &LinkBackend::measured, this, &LinkWorker::publish);
    if (!backend_->start()) {
        backend_.reset();
        publish();
        emit owner_.closed();
        return;
    }
    publish();
}

void LinkWorker::onState(SessionState s) {
    publish();
    emit owner_.stateChanged(s);
}

void LinkWorker::close() {
    if (!backend_) return;
    backend_.reset();  // the hand stopped first; the port is released
    publish();
    emit owner_.closed();
}

void LinkWorker::stream() {
    if (backend_) backend_->stream();
}

void LinkWorker::emergencyStop() {
    if (backend_) backend_->emergencyStop();
    publish();
}

void LinkWorker::shutdown() {
    backend_.reset();
    delete timer_;
    timer_ = nullptr;
}

void LinkWorker::publish() {
    HandSnapshot& s = owner_.snapshots_.back();
    s.serial = ++serial_;
    s.sessionOpen = backend_ != nullptr;
    s.priorityKind = timer_ ? int(priority_.kind) : -1;
    s.priorityValue = priority_.value;
    const TeleopLoop* loop = source_.loop();
    if (loop) {
        const auto& d = loop->solution().displacement;
        s.hasDisplacement = true;
        Eigen::Map<Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(s.rotation.data()) = d.rotation;
        Eigen::Map<Eigen::Vector3d>(s.translation.data()) = d.translation;
    } else {
        s.hasDisplacement = false;
    }
    if (!backend_) {
        s.state = SessionState::Closed;
        s.commanding = s.heldAfterLoss = false;
        s.telemetryCount = 0;
        s.telemetryUs = 0;
        s.withheld = Verdict{};
        owner_.snapshots_.publish();
        return;
    }
    backend_->fill(s);
    const Verdict v = s.withheld;
    owner_.snapshots_.publish();
    // Explained only when the reason changes (explain() may allocate; not per frame).
    if (v == explained_) return;
    explained_ = v;
    emit owner_.withheldExplained(v.reason == Withheld::None ? QString() : source_.explain(v));
}

}  // namespace trigrasp::hw
