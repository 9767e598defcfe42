// HandPanel: the live text of session state, hand status and link
// statistics, each hand value with its age; the alarm of a lost link.
#include <QLabel>
#include <QLocale>
#include <cmath>

#include "hand/HandPanel.h"
#include "hw/codec/ForceLimit.h"
#include "hw/link/Clock.h"

namespace trigrasp::widgets {
namespace {

/// "12 ms" below a second, "1.3 s" from there on, in the user's locale.
QString ageText(qint64 us) {
    const QLocale loc;
    if (us < 1'000'000) return HandPanel::tr("%1 ms").arg(us / 1000);
    return HandPanel::tr("%1 s").arg(loc.toString(double(us) * 1e-6, 'f', 1));
}

/// A hand value with its age; greyed out (disabled) and marked stale past kStaleMs.
void showAged(QLabel* label, const QString& text, qint64 ageUs) {
    const bool stale = ageUs > qint64(HandPanel::kStaleMs) * 1000;
    //: %1 a hand value, %2 how long ago the TELEMETRY it comes from arrived.
    label->setText(stale
                       ? HandPanel::tr("%1 — %2 old: no TELEMETRY since").arg(text, ageText(ageUs))
                       : HandPanel::tr("%1 (%2 ago)").arg(text, ageText(ageUs)));
    label->setEnabled(!stale);
    label->setProperty("stale", stale);
}

bool expectsTelemetry(hw::SessionState s) {
    return s == hw::SessionState::Approaching || s == hw::SessionState::Settling ||
           s == hw::SessionState::Streaming || s == hw::SessionState::Holding ||
           s == hw::SessionState::Stopped;
}

}  // namespace

void HandPanel::updateStatus() {
    const hw::HandSnapshot& s = snapshot();
    if (!connected_ || !s.sessionOpen) {
        state_->setText(!hasLoop_    ? tr("No grasp to teleoperate.")
                        : connected_ ? tr("Connecting…")
                                     : tr("Not connected."));
        for (QLabel* l : {handStatus_, forces_, linkStats_}) {
            l->clear();
            l->setEnabled(true);
            l->setProperty("stale", false);
        }
        return;
    }
    QString state = tr("State: %1").arg(hw::Session::stateName(s.state));
    if ((s.state == hw::SessionState::Streaming || s.state == hw::SessionState::Settling) &&
        s.withheld.reason != hw::Withheld::None && !withheldText_.isEmpty())
        //: Forces are not sent while the solution is infeasible; only HEARTBEAT frames keep the
        //: link alive.
        state += tr(" — forces withheld: %1").arg(withheldText_);
    if (s.heldAfterLoss && !s.commanding)
        //: After the link to the hand was lost, whatever hand answers again gets no force until the
        //: user asks.
        state += tr(" — held after the link was lost: no force until Stream is pressed again");
    state_->setText(state);

    if (s.telemetryCount == 0) {
        handStatus_->setText(tr("Hand: no TELEMETRY yet"));
        handStatus_->setEnabled(true);
        handStatus_->setProperty("stale", false);
        forces_->clear();
    } else {
        const qint64 ageUs = hw::monotonicUs() - s.telemetryUs;
        const QLocale loc;
        const std::uint8_t st = s.telemetry.status;
        QStringList bits;
        if (st & hw::kStatusRelaxed) bits << tr("relaxed");
        //: The hand's own watchdog: it relaxes after 100 ms without a valid frame.
        if (st & hw::kStatusWatchdog) bits << tr("watchdog tripped");
        if (st & hw::kStatusOverForce) bits << tr("refused an over-force command");
        const QString name = QString::fromUtf8(s.name.data(), s.nameLen);
        if (s.backend == hw::LinkBackendKind::Dynamixel)
            // No HELLO_ACK on a servo bus: no name, and no force limit of
            // its own (each servo's current limit bounds its joint instead).
            showAged(handStatus_,
                     tr("Servo bus: each joint's force bounded by its servo's current limit; "
                        "status: %1")
                         .arg(s.commanding ? tr("commanding forces") : tr("no forces")),
                     ageUs);
        else
            showAged(
                handStatus_,
                tr("Hand: %1, max force %2 / %3 / %4 N; status: %5")
                    // One pass in the user's locale: a "%2" in the hand's own name stays as it is.
                    .arg(name.isEmpty() ? tr("(none yet)") : name,
                         loc.toString(double(s.maxForceN[0]), 'g', 6),
                         loc.toString(double(s.maxForceN[1]), 'g', 6),
                         loc.toString(double(s.maxForceN[2]), 'g', 6),
                         bits.isEmpty() ? tr("armed") : bits.join(QStringLiteral(", "))),
                ageUs);
        QStringList measured;
        for (int f = 0; f < 3; ++f) {
            const double m = hw::forceMagnitudeN(s.telemetry.forcesN, f);
            //: Magnitude of the force a finger measures, in newtons; "no sensor" when the hand
            //: reports NaN.
            measured << (std::isnan(m)
                             ? tr("finger %1: no sensor").arg(f + 1)
                             : tr("finger %1: %2 N").arg(f + 1).arg(loc.toString(m, 'f', 2)));
        }
        showAged(forces_, tr("Measured forces: %1").arg(measured.join(QStringLiteral(", "))),
                 ageUs);
    }

    const QLocale loc;
    const hw::LinkCounters& k = s.counters;
    linkStats_->setText(
        tr("Link at %1 Hz: sent %2 (commands %3, heartbeats %4, withheld %5); received %6 "
           "(telemetry %7); lost %8; CRC errors %9; bad frames %10; reconnects %11; "
           "telemetry to command %12 µs median, %13 µs max")
            .arg(s.rateHz)
            .arg(k.framesSent)
            .arg(k.commandsSent)
            .arg(k.heartbeatsSent)
            .arg(k.commandsWithheld)
            .arg(k.framesReceived)
            .arg(k.telemetryReceived)
            .arg(k.lost)
            .arg(k.crcErrors)
            .arg(k.badFrames)
            .arg(k.reconnects)
            .arg(loc.toString(k.latencyMedianUs, 'f', 0))
            .arg(loc.toString(k.latencyMaxUs, 'f', 0)));
}

void HandPanel::updateAlarm() {
    const hw::HandSnapshot& s = snapshot();
    QString text;
    if (connected_ && s.sessionOpen) {
        const qint64 ageUs = s.telemetryCount > 0 ? hw::monotonicUs() - s.telemetryUs : 0;
        if (s.state == hw::SessionState::Reconnecting ||
            s.state == hw::SessionState::WaitingForDevice)
            text =
                s.telemetryCount > 0
                    //: The banner over the 3D view and the status bar when the hand link is gone.
                    ? tr("Hand link lost: no TELEMETRY for %1; the hand gets no force")
                          .arg(ageText(ageUs))
                    : tr("Hand link lost: the hand gets no force");
        else if (s.heldAfterLoss && !s.commanding)
            text = tr("Hand link was lost: held, no force until Stream is pressed again");
        else if (expectsTelemetry(s.state) && ageUs > qint64(kStaleMs) * 1000)
            text = tr("Hand link: no TELEMETRY for %1").arg(ageText(ageUs));
    }
    if (text == alarm_) return;
    alarm_ = text;
    emit alarmChanged(text);
}

}  // namespace trigrasp::widgets
