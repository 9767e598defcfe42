#include "hw/link/SessionBackend.h"

namespace trigrasp::hw {

SessionBackend::SessionBackend(CommandSource& source, const SessionConfig& config)
    : session_(source), config_(config) {
    connect(&session_, &Session::notice, this, &LinkBackend::notice);
    connect(&session_, &Session::stateChanged, this, &LinkBackend::stateChanged);
    connect(&session_, &Session::telemetryReceived, this, &LinkBackend::measured);
}

bool SessionBackend::start() { return session_.start(config_); }

void SessionBackend::fill(HandSnapshot& s) const {
    const Session& x = session_;
    s.backend = LinkBackendKind::TriGrasp;
    s.state = x.state();
    s.commanding = x.commanding();
    s.heldAfterLoss = x.heldAfterLoss();
    s.rateHz = x.rateHz();
    const LinkStats& k = x.stats();
    s.telemetryCount = k.telemetryReceived;
    s.telemetryUs = x.lastTelemetryAtUs();
    s.telemetry = x.lastTelemetry();
    s.withheld = x.withheld();
    s.maxForceN = x.hand().maxForceN;
    s.name = x.handNameBytes();
    s.nameLen = x.handNameLength();
    LinkCounters& c = s.counters;
    c.framesSent = k.framesSent;
    c.commandsSent = k.commandsSent;
    c.heartbeatsSent = k.heartbeatsSent;
    c.hellosSent = k.hellosSent;
    c.estopsSent = k.estopsSent;
    c.framesReceived = k.framesReceived;
    c.telemetryReceived = k.telemetryReceived;
    c.telemetryRefused = k.telemetryRefused;
    c.lost = k.lost;
    c.crcErrors = k.crcErrors;
    c.badFrames = k.badFrames;
    c.commandsWithheld = k.commandsWithheld;
    c.commandsSkipped = k.commandsSkipped;
    c.reconnects = k.reconnects;
    c.handWatchdogTrips = k.handWatchdogTrips;
    c.latencyMedianUs = k.processingUs.median();
    c.latencyMaxUs = k.processingUs.max();
    const GapHistogram& g = x.sendGaps();
    c.sendGaps = g.count();
    c.sendLate = g.late();
    c.sendGapP50Ms = g.quantileMs(0.5);
    c.sendGapP90Ms = g.quantileMs(0.9);
    c.sendGapP99Ms = g.quantileMs(0.99);
    c.sendGapMaxUs = g.maxUs();
}

}  // namespace trigrasp::hw
