// Session: what the host does with each frame from the hand.
#include <cmath>

#include "hw/codec/ForceLimit.h"
#include "hw/link/Clock.h"
#include "hw/link/Session.h"

namespace trigrasp::hw {

void Session::onFrame(const Message& m, qint64 receivedUs) {
    switch (m.type) {
        case MsgType::Telemetry:
            onTelemetry(std::get<Telemetry>(m.body), receivedUs);
            break;
        case MsgType::HelloAck:
            onHelloAck(std::get<HelloAck>(m.body), receivedUs);
            break;
        case MsgType::Ack:
            if (estopSeq_ >= 0 && std::get<Ack>(m.body).ackedSeq == estopSeq_) {
                if (state_ == SessionState::Stopped)
                    say(NoticeLevel::Info, tr("the hand acknowledged the emergency stop"));
                handMayHoldCommand_ = false;
                estopSeq_ = -1;
            }
            break;
        case MsgType::Error: {
            const auto& e = std::get<ErrorMsg>(m.body);
            say(NoticeLevel::Warning, tr("the hand reports error %1: %2")
                                          .arg(e.code)
                                          .arg(QString::fromUtf8(e.text.data(), e.textLen)));
            break;
        }
        default:
            break;  // host-to-hand types from the hand are ignored
    }
}

void Session::onHelloAck(const HelloAck& a, qint64 nowUs) {
    if (state_ != SessionState::Connecting && state_ != SessionState::Reconnecting) return;
    QString problem;
    if (a.version != kProtocolVersion)
        problem = tr("the hand speaks protocol version %1, expected %2")
                      .arg(a.version)
                      .arg(kProtocolVersion);
    else if (a.fingers != 3)
        problem = tr("the hand reports %1 fingers, expected 3").arg(a.fingers);
    for (int f = 0; f < 3 && problem.isEmpty(); ++f)
        if (!std::isfinite(a.maxForceN[f]) || a.maxForceN[f] <= 0.0f)
            //: max_force is the largest force (newtons) a finger may be commanded to apply.
            problem =
                tr("the hand reports max_force %1 N for finger %2, expected a positive number")
                    .arg(double(a.maxForceN[f]))
                    .arg(f + 1);
    if (!problem.isEmpty()) {
        incompatibility_ = problem;
        say(NoticeLevel::Error, problem);
        setState(SessionState::Incompatible);
        return;
    }
    incompatibility_.clear();
    hand_.name = QString::fromUtf8(a.name.data(), a.nameLen);
    handName_ = a.name;
    handNameLen_ = a.nameLen;
    hand_.maxForceN = a.maxForceN;
    source_.onConnected(hand_.maxForceN);
    reportedNoHand_ = false;
    lastStatus_ = 0;
    withheld_ = Verdict{};
    lastTelemetryUs_ = nowUs;
    if (wantStream_)
        beginApproach(nowUs);
    else
        setState(SessionState::Holding);
    say(NoticeLevel::Info,
        //: The fingers first move to the planned grasp with zero force.
        tr("connected to %1 (max force %2, %3, %4 N); %5")
            .arg(hand_.name.isEmpty() ? tr("an unnamed hand") : hand_.name)
            .arg(double(a.maxForceN[0]))
            .arg(double(a.maxForceN[1]))
            .arg(double(a.maxForceN[2]))
            .arg(wantStream_      ? tr("approaching the grasp at %1 Hz").arg(rateHz_)
                 : heldAfterLoss_ ? tr("held after the lost link: heartbeats only, no force until "
                                       "asked to stream "
                                       "again")
                                  : tr("holding until asked to stream")));
}

void Session::beginApproach(qint64 nowUs) {
    source_.onApproach();  // every approach aims at the plan, whatever grasp was taken after the
                           // last one
    approachStartUs_ = nowUs;
    pending_ = Command{};
    pending_.tipsM = source_.approachTargets();
    pendingValid_ = true;
    nextCommandUs_ = nowUs;
    settlePending_ = false;  // onApproach() dropped one still under way
    forcesAnnounced_ = forcesSinceApproach_ = false;
    withheld_ = Verdict{};
    setState(SessionState::Approaching);
}

void Session::reportStatus(std::uint8_t status) {
    const std::uint8_t rising = status & ~lastStatus_;
    lastStatus_ = status;
    if (rising & kStatusWatchdog) ++stats_.handWatchdogTrips;
    if (rising & kStatusWatchdog)
        say(NoticeLevel::Warning,
            tr("the hand's watchdog tripped: it got no frame for 100 ms and relaxed"));
    if (rising & kStatusOverForce)
        say(NoticeLevel::Warning, tr("the hand refused a command above its force limit"));
}

namespace {

/// Index (0..8) of the first fingertip coordinate that is NaN or infinite, or -1.
int firstNonFiniteTip(const Floats9& tipsM) {
    for (int i = 0; i < 9; ++i)
        if (!std::isfinite(tipsM[i])) return i;
    return -1;
}

}  // namespace

void Session::onTelemetry(const Telemetry& t, qint64 nowUs) {
    ++stats_.telemetryReceived;
    lastTelemetryUs_ = lastTelemetryAtUs_ = nowUs;  // the hand is alive, whatever its tips say
    reportStatus(t.status);
    if (commanding() && (t.status & kStatusRelaxed))
        lose(tr("the hand relaxed on its own (status 0x%1): re-arming it with HELLO, then holding "
                "without "
                "forces until asked to stream again")
                 .arg(t.status, 2, 16, QLatin1Char('0')));
    // Checked at the door: the approach, the tracker and the listeners see finite tips only.
    const int bad = firstNonFiniteTip(t.tipsM);
    if (bad >= 0) {
        refuseTelemetry(t, bad);
        return;
    }
    if (tipsRefused_) {
        tipsRefused_ = false;
        say(NoticeLevel::Info, tr("TELEMETRY fingertip positions are finite again"));
    }
    lastTelemetry_ = t;
    if (state_ == SessionState::Settling) settlePending_ ? adoptSettle() : checkSettled(t, nowUs);
    if (state_ == SessionState::Approaching) checkApproach(t, nowUs);
    if (state_ == SessionState::Streaming) {
        computeCommand(t);
        if (pendingValid_ && commandDue(nowUs)) writeCommand(monotonicUs());
    }
    emit telemetryReceived(t, nowUs);
}

void Session::refuseTelemetry(const Telemetry& t, int index) {
    ++stats_.telemetryRefused;
    lastTelemetry_.status = t.status;
    if (state_ == SessionState::Streaming && pendingValid_) {
        pendingValid_ =
            false;  // computed from older tips: not sent while the current ones are unknown
        ++stats_.commandsWithheld;
    }
    if (tipsRefused_) return;
    tipsRefused_ = true;
    const float v = t.tipsM[index];
    //: %1 finger number, %2 coordinate (x, y or z), %3 NaN, +inf or -inf.
    say(NoticeLevel::Warning,
        tr("TELEMETRY finger %1 %2 is %3: expected finite fingertip positions (m); "
           "ignoring such frames and sending no forces until they are finite")
            .arg(index / 3 + 1)
            .arg(QLatin1Char("xyz"[index % 3]))
            .arg(std::isnan(v) ? QStringLiteral("NaN")
                               : (v > 0 ? QStringLiteral("+inf") : QStringLiteral("-inf"))));
}

namespace {

/// The largest Euclidean distance of a fingertip in a to the same one in b, and its finger (1..3).
double worstTipDistance(const Floats9& a, const Floats9& b, int& finger) {
    double worst = 0.0;
    finger = 0;
    for (int f = 0; f < 3; ++f) {
        double d2 = 0;
        for (int k = 0; k < 3; ++k) {
            const double d = double(a[3 * f + k]) - double(b[3 * f + k]);
            d2 += d * d;
        }
        const double d = std::sqrt(d2);
        if (!(d <= worst)) {
            worst = d;
            finger = f + 1;
        }
    }
    return worst;
}

}  // namespace

void Session::checkApproach(const Telemetry& t, qint64 nowUs) {
    worstApproachM_ = worstTipDistance(t.tipsM, pending_.tipsM, worstApproachFinger_);
    if (worstApproachM_ > config_.approachToleranceM || !std::isfinite(worstApproachM_)) return;
    // Within the tolerance is not at rest: an unblocked finger still moves
    // towards its target. The targets, with zero forces, go on until no
    // fingertip moves any more (checkSettled).
    approachDoneUs_ = nowUs;
    previousTips_ = t.tipsM;
    worstSettleMoveM_ = 0.0;
    worstSettleMoveFinger_ = 0;
    withheld_ = Verdict{Withheld::Settling};
    setState(SessionState::Settling);
    say(NoticeLevel::Info, tr("approach done: every fingertip within %1 mm of its target")
                               .arg(config_.approachToleranceM * 1000.0));
}

void Session::checkSettled(const Telemetry& t, qint64 nowUs) {
    worstSettleMoveM_ = worstTipDistance(t.tipsM, previousTips_, worstSettleMoveFinger_);
    previousTips_ = t.tipsM;
    worstApproachM_ = worstTipDistance(t.tipsM, pending_.tipsM, worstApproachFinger_);
    if (!(worstSettleMoveM_ < config_.settleToleranceM) ||
        !(worstApproachM_ <= config_.approachToleranceM))
        return;
    // Once per approach: the source takes its grasp here (it may solve and
    // allocate, off this thread); the targets go on until it is done.
    settlePending_ = true;
    settledAtUs_ = nowUs;
    source_.beginSettle(t);
    adoptSettle();
}

void Session::adoptSettle() {
    if (!settlePending_ || !source_.settleReady()) return;
    settlePending_ = false;
    const QString taken = source_.finishSettle();
    const qint64 ms = (settledAtUs_ - approachDoneUs_) / 1000;
    say(NoticeLevel::Info,
        taken.isEmpty() ? tr("fingertips settled after %1 ms").arg(ms)
                        : tr("fingertips settled after %1 ms: %2").arg(QString::number(ms), taken));
    setState(SessionState::Streaming);  // forces from the next frame on; withheld_ stays Settling
                                        // until computed
}

void Session::computeCommand(const Telemetry& t) {
    pendingTelemetryUs_ = lastTelemetryUs_;  // when the TELEMETRY behind these forces came
    Verdict v = source_.compute(t, pending_);
    if (v.reason == Withheld::None) {
        for (float x : pending_.forcesN)
            if (!std::isfinite(x)) v.reason = Withheld::NonFinite;
        for (float x : pending_.tipsM)
            if (!std::isfinite(x)) v.reason = Withheld::NonFinite;
    }
    if (v.reason == Withheld::None) {
        const int f = firstFingerOverLimit(pending_.forcesN, hand_.maxForceN);
        if (f >= 0)
            v = Verdict{Withheld::OverLimit, 0, f + 1, forceMagnitudeN(pending_.forcesN, f),
                        hand_.maxForceN[f]};
    }
    pendingValid_ = v.reason == Withheld::None;
    pending_.flags = pendingValid_ ? kFlagFeasible : 0;
    if (!pendingValid_) ++stats_.commandsWithheld;
    const bool changed =
        v.reason != withheld_.reason || v.code != withheld_.code || v.finger != withheld_.finger;
    withheld_ = v;
    // "commanding forces" is said by writeCommand(), once a COMMAND with forces is out.
    if (!changed || pendingValid_) return;
    forcesAnnounced_ = false;
    say(NoticeLevel::Warning,
        tr("not sending forces, staying on HEARTBEAT: %1").arg(source_.explain(v)));
}

}  // namespace trigrasp::hw
