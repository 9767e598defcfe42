#include "hw/dxlhand/DxlBackend.h"

#include <iterator>

#include "hand/HandTypes.h"
#include "hw/teleop/TeleopLoop.h"

namespace trigrasp::hw {

namespace {

std::array<grasp::Vec3, 3> inwardNormals(const TeleopLoop& loop) {
    std::array<grasp::Vec3, 3> n;
    for (int j = 0; j < 3; ++j) n[j] = loop.planned().spec().contacts[j].normalInward;
    return n;
}

}  // namespace

DxlBackend::DxlBackend(CommandSource& source, const TeleopLoop& loop, const DxlLinkConfig& config)
    : hand_(hand::loadHand(config.handFile)), config_(config.bus) {
    if (hand_.file.servos.empty())
        throw hand::HandError(Text(TG_TEXT("trigrasp::hw::DxlBackend",
                                           "%1: servos: missing; the DYNAMIXEL backend needs a "
                                           "servo for every finger joint (docs/dynamixel.md)"),
                                   {config.handFile}));
    servos_ = servoChannels(hand_);
    config_.operatingMode = operatingModeOf(hand_.file);
    config_.holdUntilStream = true;
    std::optional<Eigen::Isometry3d> mount = config.worldFromHand;
    if (!mount) mount = palmDownMount(hand_.model, loop.planned().spec());
    if (!mount)
        throw hand::HandError(Text(TG_TEXT("trigrasp::hw::DxlBackend",
                                           "%1: palm down above the contacts, at no height from 1 "
                                           "to 30 cm do the fingers reach all three"),
                                   {config.handFile}));
    kinematics_ = std::make_unique<HandServoKinematics>(hand_.model, *mount, inwardNormals(loop));
    session_ = std::make_unique<DxlSession>(source, *kinematics_, servos_);
    connect(session_.get(), &DxlSession::notice, this, &LinkBackend::notice);
    connect(session_.get(), &DxlSession::stateChanged, this,
            [this](DxlState s) { emit stateChanged(stateOf(s)); });
    connect(session_.get(), &DxlSession::measured, this, &LinkBackend::measured);
}

DxlBackend::~DxlBackend() {
    session_->close();  // goal current 0, torque off for every servo, the port closed
}

bool DxlBackend::start() { return session_->start(config_); }

SessionState DxlBackend::stateOf(DxlState s) {
    // In DxlState's order; the bus has no HELLO to refuse and no port to wait for.
    static constexpr SessionState kStates[] = {SessionState::Closed,       SessionState::Connecting,
                                               SessionState::Approaching,  SessionState::Settling,
                                               SessionState::Streaming,    SessionState::Holding,
                                               SessionState::Reconnecting, SessionState::Stopped};
    static_assert(std::size(kStates) == std::size_t(DxlState::Stopped) + 1);
    return kStates[std::size_t(s)];
}

void DxlBackend::fill(HandSnapshot& s) const {
    const DxlSession& x = *session_;
    const DxlStats& k = x.stats();
    s.backend = LinkBackendKind::Dynamixel;
    s.state = stateOf(x.state());
    s.commanding = x.state() == DxlState::Streaming;
    s.heldAfterLoss = x.heldAfterLoss();
    s.rateHz = x.rateHz();
    s.telemetryCount = x.framesMeasured();
    s.telemetryUs = x.framesMeasured() > 0 ? x.lastMeasuredUs() : 0;
    s.telemetry = x.lastMeasured();
    s.withheld = x.withheld();
    s.maxForceN.fill(0.0f);  // the servos' current limits bound the forces instead
    s.nameLen = 0;
    LinkCounters& c = s.counters;
    c = LinkCounters{};
    c.framesSent = k.syncReads + k.syncWrites;
    c.commandsSent = k.forceFrames;
    c.framesReceived = k.statuses;
    c.telemetryReceived = x.framesMeasured();
    c.lost = k.missingStatuses;
    c.crcErrors = x.decoderStats().badCrc;
    c.badFrames = x.decoderStats().badPackets();
    c.commandsWithheld = k.withheld;
    c.reconnects = k.reconnects;
    c.latencyMedianUs = k.replyToWriteUs.median();
    c.latencyMaxUs = k.replyToWriteUs.max();
}

}  // namespace trigrasp::hw
