// Session: timing — HELLO retries, heartbeats, the host watchdog, the
// approach (and settle) timeout, reopening a lost port, and the COMMAND schedule.
#include <algorithm>

#include "hw/codec/ForceLimit.h"
#include "hw/link/Clock.h"
#include "hw/link/Session.h"

namespace trigrasp::hw {
namespace {
constexpr qint64 kCatchUpPeriods = 4;
constexpr qint64 kCatchUpUs = 25'000;  ///< late by more than this (and 4 periods): start over
}  // namespace

void Session::serviceTick() {
    const qint64 now = monotonicUs();
    switch (state_) {
        case SessionState::WaitingForDevice: {
            if (now < nextReopenUs_) return;
            QString error;
            if (!link_.open(config_.port, config_.baud, error)) {
                nextReopenUs_ = now + kReopenMs * 1000;
                return;
            }
            ++stats_.reconnects;
            //: It may be another hand, or the same one after a power cycle: it gets no force until
            //: the user asks.
            say(NoticeLevel::Info,
                tr("the port %1 is back: a HELLO, then holding without forces until asked to "
                   "stream again")
                    .arg(config_.port));
            if (!resumeAfterReopen_) {
                setState(SessionState::Stopped);
                break;
            }
            helloCount_ = 0;
            setState(SessionState::Reconnecting);
            sendHello();
            return;
        }
        case SessionState::Connecting:
        case SessionState::Reconnecting:
            if (now - helloSentUs_ < kHelloRetryMs * 1000) break;
            if (state_ == SessionState::Connecting && helloCount_ >= config_.helloAttempts &&
                !reportedNoHand_) {
                reportedNoHand_ = true;
                const QString what =
                    tr("no hand answered: %1 HELLO frames %2 ms apart on %3 got no HELLO_ACK")
                        .arg(helloCount_)
                        .arg(kHelloRetryMs)
                        .arg(config_.port);
                if (!config_.retryAfterNoHand) {
                    say(NoticeLevel::Error, what);
                    close();
                    emit noHandAnswered();
                    return;
                }
                say(NoticeLevel::Error, tr("%1; still trying").arg(what));
                setState(SessionState::Reconnecting);
                emit noHandAnswered();
            }
            sendHello();
            return;
        case SessionState::Approaching:
        case SessionState::Settling:
        case SessionState::Streaming:
        case SessionState::Holding:
            if (now - lastTelemetryUs_ >= kHostWatchdogMs * 1000) {
                lose(handMayHoldCommand_
                         ? tr("no TELEMETRY for %1 ms: stopped commanding and sent ESTOP; "
                              "reconnecting with HELLO, "
                              "then holding without forces until asked to stream again")
                               .arg((now - lastTelemetryUs_) / 1000)
                         : tr("no TELEMETRY for %1 ms: stopped commanding; reconnecting with "
                              "HELLO, then holding "
                              "without forces until asked to stream again")
                               .arg((now - lastTelemetryUs_) / 1000));
                return;
            }
            if (state_ == SessionState::Settling)
                adoptSettle();  // a grasp taken between two frames
            // The timeout covers the approach and the settling after it: no forces until both are
            // done.
            if ((state_ == SessionState::Approaching || state_ == SessionState::Settling) &&
                now - approachStartUs_ >= config_.approachTimeoutMs * 1000LL) {
                failApproach();
                return;
            }
            break;
        case SessionState::Closed:
        case SessionState::Stopped:
        case SessionState::Incompatible:
            break;
    }
    if (link_.isOpen() && now - lastSentUs_ >= kHeartbeatMs * 1000 && sendFrame(makeHeartbeat()))
        ++stats_.heartbeatsSent;
}

void Session::failApproach() {
    const bool settling =
        state_ == SessionState::Settling && worstApproachM_ <= config_.approachToleranceM;
    pendingValid_ = false;
    wantStream_ = false;
    withheld_ = Verdict{};
    setState(SessionState::Holding);
    if (settling)
        //: Settle tolerance: how far a fingertip may move between two TELEMETRY frames and count as
        //: at rest.
        say(NoticeLevel::Error,
            tr("approach failed: after %1 s the fingertips have not settled: finger %2 still "
               "moved %3 mm between two TELEMETRY frames (settle tolerance %4 mm); not "
               "commanding forces")
                .arg(config_.approachTimeoutMs / 1000.0)
                .arg(worstSettleMoveFinger_)
                .arg(worstSettleMoveM_ * 1000.0, 0, 'f', 2)
                .arg(config_.settleToleranceM * 1000.0));
    else
        say(NoticeLevel::Error,
            tr("approach failed: after %1 s finger %2 is still %3 mm from its target "
               "(tolerance %4 mm); not commanding forces")
                .arg(config_.approachTimeoutMs / 1000.0)
                .arg(worstApproachFinger_)
                .arg(worstApproachM_ * 1000.0, 0, 'f', 1)
                .arg(config_.approachToleranceM * 1000.0));
    emit approachFailed();
}

bool Session::commandDue(qint64 nowUs) const { return nowUs >= nextCommandUs_ - periodUs_ / 4; }

void Session::commandTick() {
    if (!commanding() || !pendingValid_) return;
    const qint64 now = monotonicUs();
    if (commandDue(now)) writeCommand(now);
}

bool Session::writeCommand(qint64 nowUs) {
    // The last gate before the wire: nothing over max_force ever leaves.
    if (firstFingerOverLimit(pending_.forcesN, hand_.maxForceN) >= 0) {
        pendingValid_ = false;
        ++stats_.commandsWithheld;
        return false;
    }
    pending_.tUs = static_cast<std::uint32_t>(nowUs);
    const int seq = link_.send(makeCommand(pending_));
    if (seq == SerialLink::kNotDraining) {
        skipCommand(nowUs);
        return false;
    }
    if (seq < 0) return false;
    lastSentUs_ = lastCommandUs_ = nowUs;
    handMayHoldCommand_ = true;
    ++stats_.commandsSent;
    // The age of the data in every COMMAND with forces, whether the TELEMETRY
    // handler or the timer writes it.
    if (pending_.flags & kFlagFeasible)
        stats_.processingUs.add(double(monotonicUs() - pendingTelemetryUs_));
    advanceSchedule(nowUs);
    if ((pending_.flags & kFlagFeasible) && !forcesAnnounced_) {
        say(NoticeLevel::Info, forcesSinceApproach_
                                   ? tr("force solution feasible again: commanding forces")
                                   : tr("commanding forces"));
        forcesAnnounced_ = forcesSinceApproach_ = true;
    }
    if (lineStalled_) {
        lineStalled_ = false;
        say(NoticeLevel::Info,
            tr("the line drains again: commanding resumes (%1 COMMAND frames skipped so far)")
                .arg(stats_.commandsSkipped));
    }
    emit commandSent(pending_, nowUs);
    return true;
}

void Session::skipCommand(qint64 nowUs) {
    // This period's COMMAND is dropped, not queued: behind unsent output it
    // would reach the hand late, with forces for fingertips long gone.
    ++stats_.commandsSkipped;
    advanceSchedule(nowUs);
    if (lineStalled_) return;
    lineStalled_ = true;
    say(NoticeLevel::Warning,
        tr("the line is not draining: the previous frame has not left the host, so COMMAND "
           "frames are skipped rather than sent late"));
}

void Session::advanceSchedule(qint64 nowUs) {
    // Keep the average rate through small delays; after a long one, start over
    // rather than burst.
    nextCommandUs_ += periodUs_;
    if (nextCommandUs_ < nowUs - std::max(kCatchUpPeriods * periodUs_, kCatchUpUs))
        nextCommandUs_ = nowUs;
}

}  // namespace trigrasp::hw
