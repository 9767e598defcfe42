// DxlSession: the frames (SYNC READ, plan, SYNC WRITE), alerts, and losing
// the bus. The per-frame path allocates nothing; a QString is made only when
// what is shown changes.
#include <algorithm>
#include <cmath>

#include "hw/dxllink/DxlSession.h"
#include "hw/dynamixel/Packet.h"
#include "hw/dynamixel/StatusError.h"
#include "hw/link/Clock.h"

namespace trigrasp::hw {

using namespace dxl;

void DxlSession::onPacket(const Packet& p, qint64 receivedUs) {
    if (!p.isStatus()) return;  // our own packet echoed by a half-duplex adapter
    if ((state_ == DxlState::Connecting || state_ == DxlState::Reconnecting) &&
        stepTimer_.isActive())
        return onStepStatus(p);
    if (readingHwError_ && alertServo_ >= 0 && p.id == servos_[alertServo_].id &&
        p.dataSize() == 1) {
        readingHwError_ = false;
        reportAlert(alertServo_, p.data()[0]);
        alertServo_ = -1;
        return;
    }
    if (awaiting_) onFrameStatus(p, receivedUs);
}

void DxlSession::frameTick() {
    const qint64 now = monotonicUs();
    // Last frame's statuses still coming (none yet, or the last one just in:
    // a busy host or bus): that frame finishes when they are in and this one
    // starts right after it. Some in, then silence: one is lost; go on now.
    const qint64 statusGapUs = std::max<qint64>(2000, 3LL * 210 * 1'000'000 / config_.baud);
    if (awaiting_ && now - readSentUs_ < statusDeadlineUs() &&
        (received_ == 0 || now - lastReplyUs_ < statusGapUs)) {
        if (!owed_) ++stats_.lateFrames;
        owed_ = true;
        if (now - lastCompleteUs_ > qint64(kMissingMs) * 1000)
            lose(tr("no complete frame for %1 ms").arg(kMissingMs));
        return;
    }
    owed_ = false;
    if (awaiting_) {
        // Last frame's statuses are not all in by their deadline: plan with what came.
        ++stats_.incompleteFrames;
        int lost = -1;
        for (std::size_t i = 0; i < servos_.size(); ++i) {
            if (got_[i]) continue;
            ++stats_.missingStatuses;
            if (++missedInRow_[i] >= kMissingFrames && lost < 0) lost = int(i);
        }
        awaiting_ = false;
        if (lost >= 0)
            return lose(
                tr("%1 missed %2 frames in a row").arg(servoName(lost)).arg(kMissingFrames));
        if (now - lastCompleteUs_ > qint64(kMissingMs) * 1000)
            return lose(tr("no complete frame for %1 ms").arg(kMissingMs));
        if (received_ > 0) finishFrame(now);
    } else if (now - lastCompleteUs_ > qint64(kMissingMs) * 1000 && state_ != DxlState::Holding) {
        return lose(tr("no complete frame for %1 ms").arg(kMissingMs));
    }
    readingHwError_ = false;
    std::uint8_t out[kMaxWirePacket];
    const std::size_t n = encodeSyncRead(kFrameReadAddress, kFrameReadLength, idList_.data(),
                                         servos_.size(), out, sizeof out);
    std::fill(got_.begin(), got_.end(), false);
    received_ = 0;
    awaiting_ = true;
    readSentUs_ = now;
    if (port_.send(out, n)) ++stats_.syncReads;
}

qint64 DxlSession::statusDeadlineUs() const {
    return std::max<qint64>(1'000'000 / std::max(1, config_.rateHz),
                            qint64(kStatusDeadlineMs) * 1000);
}

void DxlSession::onFrameStatus(const Packet& p, qint64 receivedUs) {
    const int i = servoOfId(p.id);
    if (i < 0 || got_[i]) return;
    const StatusError e = decodeStatusError(p.error());
    if (e.alert && !faulted_) {
        faulted_ = true;
        alertServo_ = i;
        ++stats_.hardwareErrors;
    }
    if (e.number != ErrorNumber::None || p.dataSize() != kFrameReadLength) {
        ++stats_.errorStatuses;
        return;  // counted missing at the next tick
    }
    const std::uint8_t* d = p.data();
    presentUnits_[i] = static_cast<std::int16_t>(getU16(d));
    ticks_[i] = static_cast<std::int32_t>(getU32(d + 6));
    got_[i] = true;
    missedInRow_[i] = 0;
    ++stats_.statuses;
    lastReplyUs_ = receivedUs;
    if (++received_ < int(servos_.size())) return;
    awaiting_ = false;
    lastCompleteUs_ = receivedUs;
    finishFrame(receivedUs);
    if (owed_ && frameTimer_.isActive()) frameTick();  // the tick that came while waiting
}

void DxlSession::finishFrame(qint64 nowUs) {
    planner_.jointsFromTicks(ticks_.data(), q_.data());
    kin_.fingertips(q_.data(), tips_);
    for (int j = 0; j < 3; ++j)
        for (int k = 0; k < 3; ++k) telemetry_.tipsM[3 * j + k] = static_cast<float>(tips_[j][k]);
    telemetry_.tUs = static_cast<std::uint32_t>(nowUs);
    telemetry_.forcesN.fill(std::nanf(""));
    telemetry_.status = 0;
    ++framesMeasured_;
    emit measured();
    bool withForces = false;
    targetsAndForces(nowUs, withForces);
    if (state_ == DxlState::Holding || state_ == DxlState::Closed || state_ == DxlState::Stopped)
        return;
    grasp::Triple targets, forces;
    for (int j = 0; j < 3; ++j) {
        targets[j] = grasp::Vec3(command_.tipsM[3 * j], command_.tipsM[3 * j + 1],
                                 command_.tipsM[3 * j + 2]);
        forces[j] = grasp::Vec3(command_.forcesN[3 * j], command_.forcesN[3 * j + 1],
                                command_.forcesN[3 * j + 2]);
    }
    planner_.plan(q_.data(), targets, withForces ? &forces : nullptr, goals_);
    if (!goals_.reached) {
        ++stats_.unreached;
        const Verdict v{Withheld::Infeasible, kUnreached, goals_.unreachedFinger + 1, 0, 0};
        if (!(v == withheld_))
            sayWithheld(v, tr("finger %1 cannot reach its target: goals held").arg(v.finger));
        return;
    }
    if (withForces && !goals_.forces) {
        ++stats_.withheld;
        // Only the servo changes the verdict: the text is made when it does.
        const Verdict v{Withheld::OverLimit, kOverCurrent - goals_.overServo,
                        servos_[goals_.overServo].finger + 1, 0.0, goals_.limitA};
        if (!(v == withheld_))
            sayWithheld(v, tr("%1 would need %2 A, above its limit of %3 A: positions only")
                               .arg(servoName(goals_.overServo))
                               .arg(goals_.overCurrentA, 0, 'f', 3)
                               .arg(goals_.limitA, 0, 'f', 3));
    } else if (withForces) {
        sayWithheld(Verdict{}, QString());
    }
    writeGoals(nowUs);
}

void DxlSession::targetsAndForces(qint64 nowUs, bool& withForces) {
    const Floats9 approach = source_.approachTargets();
    auto worstMove = [&](const Floats9& a, const Floats9& b) {
        double worst = 0.0;
        for (int j = 0; j < 3; ++j) {
            const double dx = a[3 * j] - b[3 * j], dy = a[3 * j + 1] - b[3 * j + 1],
                         dz = a[3 * j + 2] - b[3 * j + 2];
            worst = std::max(worst, std::sqrt(dx * dx + dy * dy + dz * dz));
        }
        return worst;
    };
    command_.tipsM = approach;
    command_.forcesN.fill(0.0f);
    if (state_ == DxlState::Approaching || state_ == DxlState::Settling) {
        if (nowUs - approachStartUs_ > qint64(config_.approachTimeoutMs) * 1000) {
            say(NoticeLevel::Error,
                tr("the fingers did not reach the grasp and come to rest within %1 s")
                    .arg(config_.approachTimeoutMs / 1000.0));
            setState(DxlState::Holding);
            emit approachFailed();
            return;
        }
        if (state_ == DxlState::Approaching &&
            worstMove(telemetry_.tipsM, approach) <= config_.approachToleranceM) {
            setState(DxlState::Settling);
            sayWithheld(Verdict{Withheld::Settling}, source_.explain(Verdict{Withheld::Settling}));
        } else if (state_ == DxlState::Settling && havePrevious_ &&
                   worstMove(telemetry_.tipsM, previousTips_) <= config_.settleToleranceM) {
            const QString taken = source_.onSettled(telemetry_);  // once per approach: may allocate
            if (!taken.isEmpty()) say(NoticeLevel::Info, taken);
            setState(DxlState::Streaming);
        }
        previousTips_ = telemetry_.tipsM;
        havePrevious_ = true;
        if (state_ != DxlState::Streaming) return;
    }
    if (state_ != DxlState::Streaming) return;
    const Verdict v = source_.compute(telemetry_, command_);
    if (v.reason != Withheld::None) {
        ++stats_.withheld;
        if (!(v == withheld_)) sayWithheld(v, source_.explain(v));
        return;
    }
    if (faulted_) return;  // positions only after a hardware error
    withForces = true;
}

void DxlSession::writeGoals(qint64 nowUs) {
    std::uint8_t records[kMaxServos * (kFrameWriteLength + 1)] = {};
    const std::size_t n = servos_.size();
    const std::size_t stride = kFrameWriteLength + 1;
    for (std::size_t i = 0; i < n; ++i) {
        std::uint8_t* r = records + i * stride;
        std::fill(r, r + stride, std::uint8_t(0));
        r[0] = servos_[i].id;
        putU16(r + 1, static_cast<std::uint16_t>(goals_.currentUnits[i]));
        putU32(r + 1 + 6, profileAcc_[i]);
        putU32(r + 1 + 10, profileVel_[i]);
        putU32(r + 1 + 14, static_cast<std::uint32_t>(goals_.positionTicks[i]));
    }
    std::uint8_t out[kMaxWirePacket];
    const std::size_t w =
        encodeSyncWrite(kFrameWriteAddress, kFrameWriteLength, records, n, out, sizeof out);
    if (!port_.send(out, w)) return;
    const qint64 sentUs = monotonicUs();
    ++stats_.syncWrites;
    if (goals_.forces) {
        ++stats_.forceFrames;
        stats_.replyToWriteUs.add(double(sentUs - nowUs));
    } else {
        ++stats_.positionFrames;
    }
    if (alertServo_ >= 0 &&
        !readingHwError_) {  // what the alert is about, after this frame's goals
        std::uint8_t read[32];
        readingHwError_ = port_.send(
            read,
            encodeRead(servos_[alertServo_].id, addr::HardwareErrorStatus, 1, read, sizeof read));
    }
    frame_.hostUs = sentUs;
    frame_.measured = telemetry_;
    frame_.command = command_;
    frame_.forces = goals_.forces;
    frame_.count = int(n);
    for (std::size_t i = 0; i < n; ++i) {
        const ServoChannel& s = servos_[i];
        frame_.jointRad[i] = q_[s.qIndex];
        frame_.goalCurrentA[i] = goals_.currentUnits[i] * s.ampsPerUnit();
        frame_.presentCurrentA[i] = presentUnits_[i] * s.ampsPerUnit();
    }
    emit frameWritten(frame_);
}

void DxlSession::reportAlert(int servo, std::uint8_t hwError) {
    QString what;
    for (int bit = 0; bit < 8; ++bit) {
        const std::uint8_t b = std::uint8_t(1u << bit);
        if (!(hwError & b)) continue;
        const char* name = hardwareErrorName(b);
        if (!what.isEmpty()) what += QStringLiteral(", ");
        what += name ? QString::fromLatin1(name) : tr("bit %1").arg(bit);
    }
    if (what.isEmpty()) what = tr("the alert bit, with no Hardware Error Status bit set");
    //: %1 names the servo and its joint; %2 the e-manual's names of its hardware errors.
    say(NoticeLevel::Error,
        tr("%1: hardware error (%2): force commands stopped").arg(servoName(servo), what));
}

void DxlSession::lose(const QString& why) {
    frameTimer_.stop();
    awaiting_ = false;
    streamAsked_ = false;  // a bus that comes back waits for the user (holdUntilStream)
    if (state_ == DxlState::Closed || state_ == DxlState::Stopped) return;
    say(NoticeLevel::Error, tr("%1: goals stopped, connecting again").arg(why));
    sayWithheld(Verdict{}, QString());
    setState(DxlState::Reconnecting);
    retryTimer_.start(kRetryMs);
}

void DxlSession::sayWithheld(const Verdict& v, const QString& why) {
    if (v == withheld_) return;
    withheld_ = v;
    if (v.reason != Withheld::None && !why.isEmpty()) say(NoticeLevel::Warning, why);
}

}  // namespace trigrasp::hw
