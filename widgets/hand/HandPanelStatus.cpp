// HandPanel: the live text of session state, hand status and link statistics.
#include "hand/HandPanel.h"

#include "hw/codec/ForceLimit.h"

#include <QLocale>
#include <QLabel>
#include <cmath>

namespace trigrasp::widgets {

void HandPanel::updateStatus() {
    if (!session_) {
        state_->setText(loop_ ? tr("Not connected.") : tr("No grasp to teleoperate."));
        handStatus_->clear();
        forces_->clear();
        linkStats_->clear();
        return;
    }
    const hw::Session& s = *session_;
    QString state = tr("State: %1").arg(hw::Session::stateName(s.state()));
    if ((s.state() == hw::SessionState::Streaming || s.state() == hw::SessionState::Settling) &&
        s.withheld().reason != hw::Withheld::None)
        //: Forces are not sent while the solution is infeasible; only HEARTBEAT frames keep the link alive.
        state += tr(" — forces withheld: %1").arg(loop_->explain(s.withheld()));
    state_->setText(state);

    const QLocale loc;
    const std::uint8_t st = s.lastTelemetry().status;
    QStringList bits;
    if (st & hw::kStatusRelaxed) bits << tr("relaxed");
    //: The hand's own watchdog: it relaxes after 100 ms without a valid frame.
    if (st & hw::kStatusWatchdog) bits << tr("watchdog tripped");
    if (st & hw::kStatusOverForce) bits << tr("refused an over-force command");
    handStatus_->setText(tr("Hand: %1, max force %2 / %3 / %4 N; status: %5")
                             // One pass in the user's locale: a "%2" in the hand's own name stays as it is.
                             .arg(s.hand().name.isEmpty() ? tr("(none yet)") : s.hand().name,
                                  loc.toString(double(s.hand().maxForceN[0]), 'g', 6),
                                  loc.toString(double(s.hand().maxForceN[1]), 'g', 6),
                                  loc.toString(double(s.hand().maxForceN[2]), 'g', 6),
                                  bits.isEmpty() ? tr("armed") : bits.join(QStringLiteral(", "))));

    QStringList measured;
    for (int f = 0; f < 3; ++f) {
        const double m = hw::forceMagnitudeN(s.lastTelemetry().forcesN, f);
        //: Magnitude of the force a finger measures, in newtons; "no sensor" when the hand reports NaN.
        measured << (std::isnan(m) ? tr("finger %1: no sensor").arg(f + 1)
                                   : tr("finger %1: %2 N").arg(f + 1).arg(loc.toString(m, 'f', 2)));
    }
    forces_->setText(tr("Measured forces: %1").arg(measured.join(QStringLiteral(", "))));

    const hw::LinkStats& k = s.stats();
    linkStats_->setText(tr("Link at %1 Hz: sent %2 (commands %3, heartbeats %4, withheld %5); received %6 "
                           "(telemetry %7); lost %8; CRC errors %9; bad frames %10; reconnects %11; "
                           "telemetry to command %12 µs median, %13 µs max")
                            .arg(s.rateHz())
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
                            .arg(loc.toString(k.processingUs.median(), 'f', 0))
                            .arg(loc.toString(k.processingUs.max(), 'f', 0)));
}

}  // namespace trigrasp::widgets
