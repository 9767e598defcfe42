// DxlSession: connecting to the servos, reconnecting, relaxing at close and
// E-stop (see DxlSession.h for the sequence).
#include <utility>

#include "hw/dxllink/DxlSession.h"
#include "hw/dynamixel/Packet.h"
#include "hw/dynamixel/StatusError.h"
#include "hw/link/Clock.h"

namespace trigrasp::hw {

using namespace dxl;

DxlSession::DxlSession(CommandSource& source, const ServoKinematics& kinematics,
                       const std::vector<ServoChannel>& servos, QObject* parent)
    : QObject(parent),
      source_(source),
      kin_(kinematics),
      servos_(servos),
      planner_(servos, kinematics) {
    frameTimer_.setTimerType(Qt::PreciseTimer);
    stepTimer_.setSingleShot(true);
    retryTimer_.setSingleShot(true);
    connect(&frameTimer_, &QTimer::timeout, this, &DxlSession::frameTick);
    connect(&stepTimer_, &QTimer::timeout, this, &DxlSession::onStepTimeout);
    connect(&retryTimer_, &QTimer::timeout, this, &DxlSession::beginConnect);
    connect(&port_, &DxlPort::packetReceived, this, &DxlSession::onPacket);
    connect(&port_, &DxlPort::deviceLost, this,
            [this](const QString& why) { lose(tr("the port went away: %1").arg(why)); });
    for (std::size_t i = 0; i < servos_.size() && i < std::size_t(kMaxServos); ++i)
        idList_[i] = servos_[i].id;
}

DxlSession::~DxlSession() { close(); }

QString DxlSession::servoName(int servo) const {
    if (servo < 0 || servo >= int(servos_.size())) return tr("an unknown servo");
    //: A servo on the DYNAMIXEL bus: its ID and the hand file's joint it drives.
    return tr("servo %1 (joint %2)")
        .arg(servos_[servo].id)
        .arg(QString::fromStdString(servos_[servo].joint));
}

int DxlSession::servoOfId(std::uint8_t id) const {
    for (std::size_t i = 0; i < servos_.size(); ++i)
        if (servos_[i].id == id) return int(i);
    return -1;
}

bool DxlSession::start(const DxlConfig& config) {
    config_ = config;
    QString error;
    if (servos_.empty() || servos_.size() > std::size_t(kMaxServos)) {
        say(NoticeLevel::Error, tr("the hand file names %1 servos: expected 1 to %2")
                                    .arg(servos_.size())
                                    .arg(kMaxServos));
        return false;
    }
    for (const ServoChannel& s : servos_)
        if (!s.model->currentControl && config_.operatingMode == opmode::CurrentBasedPosition) {
            say(NoticeLevel::Error,
                tr("%1 is an %2, which has no current control: current-based position control "
                   "(operating mode 5) needs XM430 servos; set operating_mode 3")
                    .arg(servoName(servoOfId(s.id)), QString::fromLatin1(s.model->name)));
            return false;
        }
    if (!port_.open(config_.port, config_.baud, error)) {
        say(NoticeLevel::Error, error);
        return false;
    }
    firstConnect_ = true;
    beginConnect();
    return true;
}

void DxlSession::restart() {
    if (!port_.isOpen()) {
        QString error;
        if (!port_.open(config_.port, config_.baud, error)) {
            say(NoticeLevel::Error, error);
            return;
        }
    }
    faulted_ = false;
    beginConnect();
}

void DxlSession::beginConnect() {
    frameTimer_.stop();
    awaiting_ = false;
    if (!port_.isOpen()) {
        QString error;
        if (!port_.open(config_.port, config_.baud, error)) {
            setState(DxlState::Reconnecting);
            retryTimer_.start(kRetryMs);
            return;
        }
    }
    port_.clearInput();
    setState(state_ == DxlState::Reconnecting ? DxlState::Reconnecting : DxlState::Connecting);
    stepServo_ = 0;
    step_ = Step::Ping;
    stepAttempt_ = 0;
    sendStep();
}

bool DxlSession::writeByte(std::uint8_t id, std::uint16_t address, std::uint8_t value) {
    std::uint8_t out[32];
    return port_.send(out, encodeWrite(id, address, &value, 1, out, sizeof out));
}

void DxlSession::sendStep() {
    const ServoChannel& s = servos_[stepServo_];
    std::uint8_t out[64];
    std::size_t n = 0;
    switch (step_) {
        case Step::Ping:
            n = encodePing(s.id, out, sizeof out);
            break;
        case Step::TorqueOff:
            writeByte(s.id, addr::TorqueEnable, 0);
            break;
        case Step::WatchdogClear:
            writeByte(s.id, addr::BusWatchdog, 0);
            break;
        case Step::ReturnDelay:
            writeByte(s.id, addr::ReturnDelayTime, 0);
            break;
        case Step::Mode:
            writeByte(s.id, addr::OperatingMode, config_.operatingMode);
            break;
        case Step::ReadHwError:
            n = encodeRead(s.id, addr::HardwareErrorStatus, 1, out, sizeof out);
            break;
        case Step::ReadLimit:
            if (!s.model->currentControl) return nextStep();
            n = encodeRead(s.id, addr::CurrentLimit, 2, out, sizeof out);
            break;
        case Step::ReadProfile:
            n = encodeRead(s.id, addr::ProfileAcceleration, 8, out, sizeof out);
            break;
        case Step::ReadPosition:
            n = encodeRead(s.id, addr::PresentPosition, 4, out, sizeof out);
            break;
        case Step::Goal: {
            // Where the servo is, with the current it may use for positions.
            std::uint8_t block[kFrameWriteLength] = {};
            putU16(block, s.model->currentControl ? planner_.limitUnits(stepServo_) : 0);
            putU32(block + 6, profileAcc_[stepServo_]);
            putU32(block + 10, profileVel_[stepServo_]);
            putU32(block + 14, static_cast<std::uint32_t>(ticks_[stepServo_]));
            // An XL430 has no Goal Current: its block starts at Goal Velocity.
            n = s.model->currentControl
                    ? encodeWrite(s.id, kFrameWriteAddress, block, kFrameWriteLength, out,
                                  sizeof out)
                    : encodeWrite(s.id, addr::GoalPosition, block + 14, 4, out, sizeof out);
            break;
        }
        case Step::WatchdogSet:
            writeByte(s.id, addr::BusWatchdog, kWatchdogValue);
            break;
        case Step::TorqueOn:
            writeByte(s.id, addr::TorqueEnable, 1);
            break;
        case Step::Done:
            return;
    }
    if (n) port_.send(out, n);
    stepTimer_.start(kStepTimeoutMs);
}

void DxlSession::nextStep() {
    stepAttempt_ = 0;
    // Step by step over every servo: all PINGs first; the goals, the
    // watchdog and torque only once every servo is set up.
    if (++stepServo_ < int(servos_.size())) return sendStep();
    stepServo_ = 0;
    if (step_ == Step::ReadPosition) planner_.setCurrentLimits(servoLimit_.data());
    step_ = static_cast<Step>(static_cast<int>(step_) + 1);
    if (step_ == Step::Done) return connected();
    sendStep();
}

void DxlSession::onStepTimeout() {
    ++stats_.setupRetries;
    if (++stepAttempt_ < kStepAttempts) return sendStep();
    connectFailed(step_ == Step::Ping
                      ? tr("%1 does not answer a PING").arg(servoName(stepServo_))
                      : tr("%1 answers a PING but not the setup").arg(servoName(stepServo_)));
}

void DxlSession::onStepStatus(const Packet& p) {
    if (p.id != servos_[stepServo_].id) return;
    const ServoChannel& s = servos_[stepServo_];
    const StatusError e = decodeStatusError(p.error());
    stepTimer_.stop();
    if (e.number != ErrorNumber::None) {
        // Steps that only tidy up (the return delay, an old watchdog error,
        // the error register, the profile kept) may be refused by a servo
        // that lacks them; the others may not.
        const bool optional = step_ == Step::ReturnDelay || step_ == Step::WatchdogClear ||
                              step_ == Step::ReadHwError || step_ == Step::ReadProfile;
        if (!optional)
            return connectFailed(
                tr("%1 refused a setup step: %2")
                    .arg(servoName(stepServo_), QString::fromLatin1(errorNumberName(e.number))));
        return nextStep();
    }
    const std::uint8_t* d = p.data();
    const std::size_t n = p.dataSize();
    switch (step_) {
        case Step::Ping: {
            const std::uint16_t model = n >= 2 ? getU16(d) : 0;
            if (model != s.model->number) {
                const ModelInfo* other = modelByNumber(model);
                return connectFailed(tr("%1 is model %2 (%3), the hand file says %4 (%5)")
                                         .arg(servoName(stepServo_))
                                         .arg(model)
                                         .arg(QString::fromLatin1(other ? other->name : "unknown"))
                                         .arg(QString::fromLatin1(s.model->name))
                                         .arg(s.model->number));
            }
            break;
        }
        case Step::ReadHwError:
            if (n >= 1 && d[0] != 0) {
                reportAlert(stepServo_, d[0]);
                return connectFailed(
                    tr("%1 reports a hardware error; power it off and on, or reboot it")
                        .arg(servoName(stepServo_)));
            }
            break;
        case Step::ReadLimit:
            servoLimit_[stepServo_] = n >= 2 ? getU16(d) : 0;
            break;
        case Step::ReadProfile:
            profileAcc_[stepServo_] = n >= 8 ? getU32(d) : 0;
            profileVel_[stepServo_] = n >= 8 ? getU32(d + 4) : 0;
            break;
        case Step::ReadPosition:
            ticks_[stepServo_] = n >= 4 ? static_cast<std::int32_t>(getU32(d)) : 0;
            break;
        default:
            break;
    }
    nextStep();
}

void DxlSession::connectFailed(const QString& why) {
    stepTimer_.stop();
    if (state_ != DxlState::Reconnecting || firstConnect_) say(NoticeLevel::Error, why);
    if (firstConnect_) emit firstConnectFailed(why);
    firstConnect_ = false;
    setState(DxlState::Reconnecting);
    retryTimer_.start(kRetryMs);
}

void DxlSession::connected() {
    if (!firstConnect_) ++stats_.reconnects;
    firstConnect_ = false;
    say(NoticeLevel::Info,
        tr("%n servo(s) ready: torque on, bus watchdog %1 ms", nullptr, int(servos_.size()))
            .arg(kWatchdogValue * kWatchdogUnitMs));
    for (std::size_t i = 0; i < servos_.size(); ++i) missedInRow_[i] = 0;
    const qint64 now = monotonicUs();
    lastCompleteUs_ = now;
    frameTimer_.start(std::max(1, 1000 / std::max(1, config_.rateHz)));
    if (config_.holdUntilStream && !std::exchange(streamAsked_, false)) {
        heldAfterLoss_ = stats_.reconnects > 0;
        setState(DxlState::Holding);
        say(NoticeLevel::Info, heldAfterLoss_ ? tr("holding: the servos are back; press Stream to "
                                                   "approach and command forces again")
                                              : tr("holding: press Stream to approach and "
                                                   "command forces"));
        frameTick();
        return;
    }
    beginApproach();
}

void DxlSession::beginApproach() {
    heldAfterLoss_ = false;
    approachStartUs_ = monotonicUs();
    havePrevious_ = false;
    source_.onApproach();
    setState(DxlState::Approaching);
    if (!frameTimer_.isActive()) frameTimer_.start(std::max(1, 1000 / std::max(1, config_.rateHz)));
    frameTick();
}

void DxlSession::stream() {
    switch (state_) {
        case DxlState::Holding:
            if (!faulted_) beginApproach();
            return;
        case DxlState::Stopped:
            streamAsked_ = true;
            restart();
            return;
        case DxlState::Connecting:
        case DxlState::Reconnecting:
            streamAsked_ = true;
            return;
        default:
            return;
    }
}

void DxlSession::relax(bool closing) {
    frameTimer_.stop();
    stepTimer_.stop();
    retryTimer_.stop();
    if (!port_.isOpen()) return;
    // Goal current 0 for every servo (their positions as last measured), then torque off.
    std::uint8_t records[kMaxServos * (kFrameWriteLength + 1)] = {};
    std::uint8_t out[kMaxWirePacket];
    const std::size_t n = servos_.size();
    for (std::size_t i = 0; i < n; ++i) {
        std::uint8_t* r = records + i * 3;
        r[0] = servos_[i].id;
        putU16(r + 1, 0);
    }
    port_.send(out, encodeSyncWrite(addr::GoalCurrent, 2, records, n, out, sizeof out));
    for (std::size_t i = 0; i < n; ++i) {
        records[i * 2] = servos_[i].id;
        records[i * 2 + 1] = 0;
    }
    port_.send(out, encodeSyncWrite(addr::TorqueEnable, 1, records, n, out, sizeof out));
    awaiting_ = false;
    for (std::size_t i = 0; i < n; ++i) {
        writeByte(servos_[i].id, addr::TorqueEnable, 0);
        port_.drain(50);
        port_.pump(5);  // its status, if it answers: the next WRITE waits for the bus
    }
    port_.drain(100);
    if (closing) port_.close();
}

void DxlSession::emergencyStop() {
    if (state_ == DxlState::Closed) return;
    relax(false);
    say(NoticeLevel::Warning, tr("E-stop: goal current 0 and torque off for every servo"));
    setState(DxlState::Stopped);
}

void DxlSession::close() {
    if (state_ == DxlState::Closed) return;
    relax(true);
    setState(DxlState::Closed);
}

void DxlSession::setState(DxlState s) {
    if (s == state_) return;
    state_ = s;
    emit stateChanged(s);
}

void DxlSession::say(NoticeLevel level, const QString& text) { emit notice(level, text); }

QString DxlSession::stateName(DxlState s) {
    switch (s) {
        case DxlState::Closed:
            return tr("closed");
        case DxlState::Connecting:
            return tr("connecting to the servos");
        case DxlState::Approaching:
            return tr("approaching");
        case DxlState::Settling:
            return tr("settling");
        case DxlState::Streaming:
            return tr("streaming");
        case DxlState::Holding:
            return tr("holding");
        case DxlState::Reconnecting:
            return tr("reconnecting to the servos");
        case DxlState::Stopped:
            return tr("stopped (E-stop)");
    }
    return {};
}

}  // namespace trigrasp::hw
