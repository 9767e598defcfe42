#include "hw/link/Session.h"

#include <algorithm>
#include <cmath>

#include "hw/codec/ForceLimit.h"
#include "hw/codec/Throughput.h"
#include "hw/link/Clock.h"

namespace trigrasp::hw {

Session::Session(CommandSource& source, QObject* parent) : QObject(parent), source_(source) {
    connect(&link_, &SerialLink::frameReceived, this, &Session::onFrame);
    connect(&link_, &SerialLink::deviceLost, this, &Session::onDeviceLost);
    service_.setTimerType(Qt::PreciseTimer);
    commandTimer_.setTimerType(Qt::PreciseTimer);
    connect(&service_, &QTimer::timeout, this, &Session::serviceTick);
    connect(&commandTimer_, &QTimer::timeout, this, &Session::commandTick);
}

Session::~Session() { close(); }

QString Session::stateName(SessionState s) {
    switch (s) {
        case SessionState::Closed:
            return tr("closed");
        case SessionState::Connecting:
            return tr("connecting");
        //: Fingers moving to the planned grasp before any force is commanded.
        case SessionState::Approaching:
            return tr("approaching");
        //: After the approach: the fingers hold the targets with zero force until they stop moving.
        case SessionState::Settling:
            return tr("settling");
        case SessionState::Streaming:
            return tr("streaming");
        case SessionState::Holding:
            return tr("holding");
        //: The hand answered but speaks another protocol version, has another finger count or bad
        //: force limits.
        case SessionState::Incompatible:
            return tr("incompatible hand");
        case SessionState::Stopped:
            return tr("emergency stopped");
        case SessionState::Reconnecting:
            return tr("reconnecting");
        case SessionState::WaitingForDevice:
            return tr("waiting for the port");
    }
    return {};
}

const LinkStats& Session::stats() const {
    const DecoderStats& d = link_.decoderStats();
    stats_.framesSent = link_.framesSent();
    stats_.framesReceived = d.frames;
    stats_.crcErrors = d.badCrc;
    stats_.badFrames = d.badFrames();
    stats_.lost = link_.rxSeq().lost();
    return stats_;
}

bool Session::start(const SessionConfig& config) {
    close();
    config_ = config;
    if (config.rateHz <= 0) {
        say(NoticeLevel::Error,
            tr("rate must be a positive number of commands per second, got %1").arg(config.rateHz));
        return false;
    }
    const RateChoice rate = chooseRate(config.rateHz, config.baud);
    rateHz_ = std::max(1, rate.rateHz);
    periodUs_ = 1'000'000 / rateHz_;
    if (rate.capped)
        say(NoticeLevel::Warning,
            //: Frames of the hand link; "baud" is the serial line speed in bits per second.
            tr("rate lowered from %1 Hz to %2 Hz: at %3 baud one direction carries at most %2 "
               "frames "
               "of 84 bytes per second (10 bits per byte)")
                .arg(config.rateHz)
                .arg(rateHz_)
                .arg(config.baud));
    QString error;
    if (!link_.open(config.port, config.baud, error)) {
        say(NoticeLevel::Error, error);
        return false;
    }
    stats_ = LinkStats{};
    wantStream_ = config.streamOnConnect;
    heldAfterLoss_ = false;
    service_.start(kServiceTickMs);
    commandTimer_.start(std::max<int>(1, static_cast<int>(periodUs_ / 4000)));
    restart();
    return true;
}

void Session::restart() {
    if (!link_.isOpen()) {
        QString error;
        if (!link_.open(config_.port, config_.baud, error)) {
            say(NoticeLevel::Error, error);
            return;
        }
    }
    helloCount_ = 0;
    reportedNoHand_ = false;
    setState(SessionState::Connecting);
    sendHello();
}

void Session::stream() {
    if (state_ == SessionState::Incompatible) {
        say(NoticeLevel::Error, tr("not streaming: %1").arg(incompatibility_));
        return;
    }
    wantStream_ = true;
    heldAfterLoss_ = false;
    if (state_ == SessionState::Holding && !(lastTelemetry_.status & kStatusRelaxed)) {
        beginApproach(monotonicUs());
        return;
    }
    restart();
}

void Session::emergencyStop() {
    wantStream_ = false;
    pendingValid_ = false;
    if (!link_.isOpen()) {
        say(NoticeLevel::Error, tr("emergency stop: the port is not open, no ESTOP could be sent"));
        return;
    }
    sendEstop();
    handMayHoldCommand_ = false;
    setState(SessionState::Stopped);
    say(NoticeLevel::Warning,
        tr("emergency stop sent: the hand relaxes and stays relaxed until the next HELLO"));
}

void Session::close() {
    if (link_.isOpen() && (commanding() || handMayHoldCommand_)) sendEstop();
    handMayHoldCommand_ = false;
    link_.flush(100);  // the ESTOP (ours or the user's) must leave before the port closes
    service_.stop();
    commandTimer_.stop();
    link_.close();
    pendingValid_ = false;
    setState(SessionState::Closed);
}

bool Session::sendFrame(const Message& m) {
    if (link_.send(m) < 0) return false;
    lastSentUs_ = monotonicUs();
    return true;
}

void Session::sendEstop() {
    estopSeq_ = link_.send(makeEstop());
    lastSentUs_ = monotonicUs();
    ++stats_.estopsSent;
}

void Session::sendHello() {
    link_.restartSeq();
    if (sendFrame(makeHello(static_cast<std::uint16_t>(rateHz_)))) ++stats_.hellosSent;
    helloSentUs_ = monotonicUs();  // sent or not, the next try is kHelloRetryMs away
    ++helloCount_;
}

void Session::setState(SessionState s) {
    if (s == state_) return;
    state_ = s;
    emit stateChanged(s);
}

void Session::say(NoticeLevel level, const QString& text) { emit notice(level, text); }

void Session::lose(const QString& why) {
    say(NoticeLevel::Warning, why);
    ++stats_.reconnects;
    pendingValid_ = false;
    holdAfterLoss();
    // The hand still hears us (heartbeats and HELLOs keep its watchdog fed)
    // and would keep the last forces: release it first; the HELLO below
    // re-arms it with nothing commanded.
    if (handMayHoldCommand_) sendEstop();
    helloCount_ = 0;
    setState(SessionState::Reconnecting);
    sendHello();
}

void Session::holdAfterLoss() {
    // Whatever answers next may be another hand, or this one after a power
    // cycle with the object gone: it gets heartbeats, never forces, until
    // stream() is asked for again.
    heldAfterLoss_ = true;
    wantStream_ = false;
}

void Session::onDeviceLost(const QString& reason) {
    say(NoticeLevel::Error,
        tr("lost the port %1 (%2): stopped commanding; reopening it every %3 ms")
            .arg(config_.port, reason)
            .arg(kReopenMs));
    pendingValid_ = false;
    holdAfterLoss();
    resumeAfterReopen_ = state_ != SessionState::Stopped;
    nextReopenUs_ = monotonicUs() + kReopenMs * 1000;
    setState(SessionState::WaitingForDevice);
}

}  // namespace trigrasp::hw
