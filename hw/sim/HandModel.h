// The simulated hand's behaviour under the protocol, driven by frames and a
// clock: handshake, servoing to commanded targets, scripted object motion,
// its own 100 ms watchdog and force limit. No I/O here.
#pragma once

#include <array>
#include <cstdint>
#include <string>

#include "hw/codec/ForceLimit.h"
#include "hw/codec/GapHistogram.h"
#include "hw/codec/Messages.h"
#include "hw/codec/SeqTracker.h"
#include "hw/sim/RigidMotion.h"

namespace trigrasp::hw::sim {

/// Where the model's frames go (with the seq the model assigned).
class FrameSink {
public:
    virtual ~FrameSink() = default;
    virtual void send(const Message& m, std::uint16_t seq) = 0;
};

struct HandConfig {
    float maxForceN = 10.0f;  ///< per finger
    double telemetryHz = 200.0;
    double tipSpeedMps = 0.25;  ///< servo speed towards the targets
    RigidMotion motion;
    std::string name = "trigrasp-handsim";
    std::uint8_t protocolVersion =
        kProtocolVersion;      ///< what HELLO_ACK claims (tests of an incompatible hand)
    std::uint8_t fingers = 3;  ///< what HELLO_ACK claims
    /// Finger 1 is stopped by the object this far short of the first target
    /// it is ever sent, along x: it cannot cross the plane x = that target's
    /// x + tipOffsetM from the side it comes from (+x when positive, -x when
    /// negative), whatever it is sent later, after a new HELLO too (the object
    /// stays where it is); targets on its own side of the plane it reaches as
    /// usual. So it holds still when sent where it is (the host following the
    /// hand), as a blocked finger does.
    float tipOffsetM = 0.0f;
    /// A noisy position sensor: TELEMETRY reports finger 1's x alternately
    /// tipJitterM / 2 above and below where it is (a jump of tipJitterM
    /// between two frames); the finger itself does not move.
    float tipJitterM = 0.0f;
    Floats9 restTipsM{0.06f, 0.0f, 0.05f, -0.03f, 0.052f, 0.05f, -0.03f, -0.052f, 0.05f};
};

struct HandStats {
    std::uint64_t hellos = 0;
    std::uint64_t commands = 0;
    std::uint64_t forceCommands = 0;  ///< COMMANDs with flags bit0 the hand accepted and applies
    std::uint64_t refused = 0;        ///< over max force
    std::uint64_t lost = 0;           ///< seq gaps of the host's frames
    std::uint64_t watchdogTrips = 0;
    std::uint64_t estops = 0;
    std::uint64_t telemetrySent = 0;
    /// The times between valid frames since the first HELLO; late() counts
    /// those over 50 ms (spec: "at least every 50 ms").
    GapHistogram gaps;
};

class HandModel {
public:
    HandModel(const HandConfig& config, FrameSink& sink);

    void onFrame(const Message& m, std::uint64_t nowUs);
    /// Advances servo, motion and watchdog; sends TELEMETRY when due.
    void tick(std::uint64_t nowUs);

    /// Counts as a valid frame for the watchdog only (for --noread-ms).
    void holdWatchdog(std::uint64_t nowUs) { lastValidUs_ = nowUs; }
    /// A failed position sensor: TELEMETRY reports finger 1's x as NaN.
    void setTipSensorFault(bool on) { tipSensorFault_ = on; }
    bool relaxed() const { return relaxed_; }
    std::uint8_t status() const;
    const Floats9& tips() const { return tips_; }
    const HandStats& stats() const { return stats_; }

private:
    void onHello(const Message& m, std::uint64_t nowUs);
    void onCommand(const Command& c, std::uint64_t nowUs);
    void relax();
    void servo(double dtS);
    void send(const Message& m) { sink_.send(m, seq_.take()); }

    HandConfig config_;
    FrameSink& sink_;
    SeqCounter seq_;
    SeqTracker hostSeq_;
    bool session_ = false;  ///< a HELLO has come
    bool relaxed_ = true;
    bool watchdogTripped_ = false;
    bool overForce_ = false;
    bool grasping_ = false;
    bool tipSensorFault_ = false;
    bool blockSet_ = false;  ///< finger 1's blocking plane is set (by the first COMMAND)
    float blockX_ = 0.0f;    ///< x of that plane
    std::uint64_t lastValidUs_ = 0;
    std::uint64_t lastTickUs_ = 0;
    std::uint64_t nextTelemetryUs_ = 0;
    std::uint64_t graspStartUs_ = 0;
    Floats9 tips_{};
    Floats9 targets_{};
    Floats9 forces_{};
    Floats9 graspTips_{};
    HandStats stats_;
};

}  // namespace trigrasp::hw::sim
