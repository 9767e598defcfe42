#include "hw/sim/HandModel.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace trigrasp::hw::sim {

namespace {
constexpr std::uint64_t kWatchdogUs = 100'000;
}

HandModel::HandModel(const HandConfig& config, FrameSink& sink)
    : config_(config), sink_(sink), tips_(config.restTipsM), targets_(config.restTipsM) {}

std::uint8_t HandModel::status() const {
    return static_cast<std::uint8_t>((relaxed_ ? kStatusRelaxed : 0) |
                                     (watchdogTripped_ ? kStatusWatchdog : 0) |
                                     (overForce_ ? kStatusOverForce : 0));
}

void HandModel::onFrame(const Message& m, std::uint64_t nowUs) {
    if (session_) stats_.gaps.add(nowUs - lastValidUs_);
    lastValidUs_ = nowUs;
    if (m.type == MsgType::Hello) {
        onHello(m, nowUs);
        return;
    }
    if (!session_) return;
    stats_.lost += hostSeq_.observe(m.seq);
    switch (m.type) {
        case MsgType::Command:
            onCommand(std::get<Command>(m.body), nowUs);
            break;
        case MsgType::Estop:
            ++stats_.estops;
            relax();
            send(makeAck(m.seq));
            break;
        default:
            break;  // HEARTBEAT keeps the watchdog fed; hand-to-host types are ignored
    }
}

void HandModel::onHello(const Message& m, std::uint64_t nowUs) {
    ++stats_.hellos;
    hostSeq_.reset();
    hostSeq_.observe(m.seq);
    send(makeAck(m.seq));
    seq_.reset();
    Message ack = makeHelloAck({config_.maxForceN, config_.maxForceN, config_.maxForceN},
                               config_.name.data(), config_.name.size());
    std::get<HelloAck>(ack.body).version = config_.protocolVersion;
    std::get<HelloAck>(ack.body).fingers = config_.fingers;
    send(ack);
    // HELLO re-arms a relaxed hand (spec: ESTOP and the watchdog last until
    // the next HELLO); it does not cancel a COMMAND in force.
    session_ = true;
    relaxed_ = false;
    watchdogTripped_ = false;
    overForce_ = false;
    nextTelemetryUs_ = nowUs;
}

void HandModel::onCommand(const Command& c, std::uint64_t nowUs) {
    ++stats_.commands;
    if (relaxed_) return;  // after ESTOP or the watchdog, only a HELLO re-arms
    for (int f = 0; f < 3; ++f) {
        if (!forceWithinLimit(c.forcesN, f, config_.maxForceN)) {
            ++stats_.refused;
            overForce_ = true;
            return;
        }
    }
    overForce_ = false;
    targets_ = c.tipsM;
    if (config_.tipOffsetM != 0.0f) {
        if (!blockSet_) {
            blockX_ = c.tipsM[0] + config_.tipOffsetM;
            blockSet_ = true;
        }
        targets_[0] = config_.tipOffsetM > 0.0f ? std::max(targets_[0], blockX_)
                                                : std::min(targets_[0], blockX_);
    }
    const bool feasible = (c.flags & kFlagFeasible) != 0;
    if (feasible) ++stats_.forceCommands;
    forces_ = feasible ? c.forcesN : Floats9{};
    if (feasible && !grasping_) {
        grasping_ = true;
        graspStartUs_ = nowUs;
        graspTips_ = tips_;
    }
    if (!feasible) grasping_ = false;
}

void HandModel::relax() {
    relaxed_ = true;
    grasping_ = false;
    forces_.fill(0.0f);
    targets_ = tips_;  // a relaxed finger forgets where it was sent
}

void HandModel::servo(double dtS) {
    if (relaxed_) return;
    if (grasping_ && config_.motion.kind != MotionKind::None) {
        tips_ = config_.motion.apply(graspTips_, double(lastTickUs_ - graspStartUs_) * 1e-6);
        return;
    }
    const double step = config_.tipSpeedMps * dtS;
    for (int f = 0; f < 3; ++f) {
        double d[3], norm2 = 0;
        for (int k = 0; k < 3; ++k) {
            d[k] = double(targets_[3 * f + k]) - tips_[3 * f + k];
            norm2 += d[k] * d[k];
        }
        const double norm = std::sqrt(norm2);
        const double scale = norm <= step ? 1.0 : step / norm;
        for (int k = 0; k < 3; ++k)
            tips_[3 * f + k] = norm <= step ? targets_[3 * f + k]
                                            : static_cast<float>(tips_[3 * f + k] + d[k] * scale);
    }
}

void HandModel::tick(std::uint64_t nowUs) {
    const double dtS = lastTickUs_ == 0 ? 0.0 : double(nowUs - lastTickUs_) * 1e-6;
    lastTickUs_ = nowUs;
    if (!session_) return;
    if (!relaxed_ && nowUs - lastValidUs_ > kWatchdogUs) {
        ++stats_.watchdogTrips;
        watchdogTripped_ = true;
        relax();
    }
    servo(dtS);
    if (nowUs < nextTelemetryUs_) return;
    const auto periodUs = static_cast<std::uint64_t>(1e6 / config_.telemetryHz);
    nextTelemetryUs_ += periodUs;  // keeps the average rate through small delays
    if (nextTelemetryUs_ + 4 * periodUs < nowUs) nextTelemetryUs_ = nowUs + periodUs;
    Telemetry t;
    t.tUs = static_cast<std::uint32_t>(nowUs);
    t.tipsM = tips_;
    if (config_.tipJitterM != 0.0f)
        t.tipsM[0] += (stats_.telemetrySent % 2 ? 0.5f : -0.5f) * config_.tipJitterM;
    if (tipSensorFault_) t.tipsM[0] = std::numeric_limits<float>::quiet_NaN();
    t.forcesN = forces_;
    t.status = status();
    ++stats_.telemetrySent;
    send(makeTelemetry(t));
}

}  // namespace trigrasp::hw::sim
