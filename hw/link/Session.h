// The host's protocol state machine over a SerialLink: HELLO and retries,
// approach, settling, streaming at a rate the baud carries, heartbeats, the host
// watchdog, ESTOP, reconnecting after the hand or its port disappears (and
// then holding: no force until stream() is asked for again).
#pragma once

#include <QObject>
#include <QString>
#include <QTimer>
#include <array>
#include <cstdint>

#include "hw/codec/Messages.h"
#include "hw/link/CommandSource.h"
#include "hw/link/LinkStats.h"
#include "hw/link/SerialLink.h"

namespace trigrasp::hw {

struct SessionConfig {
    QString port;
    int baud = 115200;
    int rateHz = 100;  ///< requested; lowered to what the baud carries
    double approachToleranceM = 0.002;
    /// After the approach, forces wait until no fingertip moved this far
    /// between two consecutive TELEMETRY frames; the grasp is then taken
    /// where the fingertips are. 0.05 mm: 1/25 of what a finger still on its
    /// way moves (the simulator servos at 0.25 m/s: 1.25 mm per frame at
    /// 200 Hz); above what a finger at rest reads (position sensing resolves
    /// about 0.01 mm; binary32 steps are 4e-9 m at 5 cm); and 1/10 of the
    /// tracker's slip tolerance (1 % of the longest grasp edge, 0.51 mm for
    /// the 5 cm box), so a finger slowing down geometrically that moved under
    /// 0.05 mm in its last frame has less than the slip tolerance left to go
    /// unless it keeps over 90 % of its speed from frame to frame.
    double settleToleranceM = 0.00005;
    int approachTimeoutMs = 5000;  ///< for the approach and the settling after it
    int helloAttempts = 3;         ///< 500 ms apart, then "no hand answered"
    bool retryAfterNoHand = true;  ///< keep sending HELLO after "no hand answered" (else close)
    bool streamOnConnect = true;  ///< approach and stream after HELLO_ACK, else hold until stream()
};

enum class SessionState {
    Closed,
    Connecting,    ///< HELLO sent, waiting for HELLO_ACK
    Approaching,   ///< commanding targets with zero forces
    Settling,      ///< approach done: still the targets with zero forces, until the fingertips rest
    Streaming,     ///< commanding forces while the solution is feasible
    Holding,       ///< connected, heartbeats only (not asked to stream, or the approach failed)
    Incompatible,  ///< the HELLO_ACK does not fit this host (version, fingers, max_force): never
                   ///< commands
    Stopped,       ///< ESTOP sent; the hand stays relaxed until restart()
    Reconnecting,  ///< lost the hand: HELLO every 500 ms until it answers, then Holding
    WaitingForDevice,  ///< the port went away: reopening every 500 ms, then Reconnecting
};

enum class NoticeLevel { Info, Warning, Error };

struct HandInfo {
    QString name;
    std::array<float, 3> maxForceN{};
};

class Session : public QObject {
    Q_OBJECT
public:
    static constexpr int kHelloRetryMs = 500;
    static constexpr int kServiceTickMs = 10;
    /// HEARTBEAT once this long has passed without a frame. Checked every
    /// service tick, so a gap is at most 20 + 10 ms plus timer latency: 20 ms
    /// of margin below the protocol's 50 ms (at 30 ms the hand saw gaps of
    /// up to 44 ms on a loaded machine, HELLO to the first COMMAND).
    static constexpr int kHeartbeatMs = 20;
    static constexpr int kHostWatchdogMs = 250;
    static constexpr int kReopenMs = 500;

    explicit Session(CommandSource& source, QObject* parent = nullptr);
    ~Session() override;

    /// Opens the port and sends HELLO. False (with a notice) when the port fails.
    bool start(const SessionConfig& config);
    /// HELLO again (opening the port if needed); approaches when streaming is wanted.
    void restart();
    /// Approach and stream: from Holding at once, otherwise after a new HELLO;
    /// refused (with the reason) while the hand is Incompatible.
    void stream();
    /// Sends ESTOP at once; commanding stops until restart() or stream().
    void emergencyStop();
    /// ESTOP first when commanding or when a COMMAND sent may still be in
    /// force (after the host watchdog, for one), then closes the port.
    void close();

    SessionState state() const { return state_; }
    bool commanding() const {
        return state_ == SessionState::Approaching || state_ == SessionState::Settling ||
               state_ == SessionState::Streaming;
    }
    const LinkStats& stats() const;
    const HandInfo& hand() const { return hand_; }
    /// The last TELEMETRY with finite fingertips (and the status of the very last one).
    const Telemetry& lastTelemetry() const { return lastTelemetry_; }
    /// monotonicUs() when the last TELEMETRY came; 0 before the first.
    qint64 lastTelemetryAtUs() const { return lastTelemetryAtUs_; }
    /// hand().name as the HELLO_ACK sent it (UTF-8, handNameLength() bytes): copied without
    /// allocating.
    const std::array<char, kMaxHandName>& handNameBytes() const { return handName_; }
    std::uint8_t handNameLength() const { return handNameLen_; }
    int rateHz() const { return rateHz_; }
    const SessionConfig& config() const { return config_; }
    /// The reason the current solution is withheld (None while it is sent;
    /// Settling while the fingertips come to rest after the approach).
    const Verdict& withheld() const { return withheld_; }
    /// The link was lost (host watchdog, port gone, hand relaxed): whatever hand answers
    /// again gets heartbeats only until stream() (cleared by it).
    bool heldAfterLoss() const { return heldAfterLoss_; }
    /// The time between frames this host sent, since the port was last opened.
    const GapHistogram& sendGaps() const { return link_.sendGaps(); }
    /// Why the hand is Incompatible (empty otherwise).
    const QString& incompatibility() const { return incompatibility_; }

    static QString stateName(SessionState s);

signals:
    void stateChanged(trigrasp::hw::SessionState s);
    void notice(trigrasp::hw::NoticeLevel level, const QString& text);
    void noHandAnswered();
    /// The approach (or the settling after it) timed out; the session holds (heartbeats only).
    void approachFailed();
    void telemetryReceived(const trigrasp::hw::Telemetry& t, qint64 receivedUs);
    void commandSent(const trigrasp::hw::Command& c, qint64 sentUs);

private:
    void onFrame(const Message& m, qint64 receivedUs);
    void onHelloAck(const HelloAck& a, qint64 nowUs);
    void onTelemetry(const Telemetry& t, qint64 nowUs);
    void refuseTelemetry(const Telemetry& t, int nonFiniteIndex);
    void onDeviceLost(const QString& reason);
    void serviceTick();
    void commandTick();
    void beginApproach(qint64 nowUs);
    void checkApproach(const Telemetry& t, qint64 nowUs);
    void checkSettled(const Telemetry& t, qint64 nowUs);
    void adoptSettle();
    void failApproach();
    void reportStatus(std::uint8_t status);
    void computeCommand(const Telemetry& t);
    bool commandDue(qint64 nowUs) const;
    bool writeCommand(qint64 nowUs);
    void skipCommand(qint64 nowUs);
    void advanceSchedule(qint64 nowUs);
    void sendHello();
    bool sendFrame(const Message& m);
    void sendEstop();
    void lose(const QString& why);
    void holdAfterLoss();
    void setState(SessionState s);
    void say(NoticeLevel level, const QString& text);

    CommandSource& source_;
    SerialLink link_;
    QTimer service_;
    QTimer commandTimer_;
    SessionConfig config_;
    SessionState state_ = SessionState::Closed;
    HandInfo hand_;
    QString incompatibility_;
    Telemetry lastTelemetry_;
    Command pending_;
    bool pendingValid_ = false;
    Verdict withheld_;
    int rateHz_ = 100;
    qint64 periodUs_ = 10000;
    int helloCount_ = 0;
    bool reportedNoHand_ = false;
    qint64 helloSentUs_ = 0;
    qint64 lastSentUs_ = 0;
    qint64 lastCommandUs_ = 0;
    qint64 lastTelemetryUs_ = 0;  ///< for the host watchdog: also set at HELLO_ACK
    qint64 lastTelemetryAtUs_ = 0;
    std::array<char, kMaxHandName> handName_{};
    std::uint8_t handNameLen_ = 0;
    qint64 pendingTelemetryUs_ =
        0;  ///< receipt of the TELEMETRY pending_'s forces were computed from
    qint64 approachStartUs_ = 0;
    qint64 nextReopenUs_ = 0;
    qint64 nextCommandUs_ = 0;
    bool resumeAfterReopen_ = true;
    bool wantStream_ = true;
    bool heldAfterLoss_ = false;
    double worstApproachM_ = 0.0;
    int worstApproachFinger_ = 0;
    qint64 approachDoneUs_ = 0;
    Floats9 previousTips_{};         ///< the fingertips of the previous TELEMETRY while settling
    double worstSettleMoveM_ = 0.0;  ///< the largest fingertip move between the last two of them
    int worstSettleMoveFinger_ = 0;
    bool settlePending_ = false;  ///< beginSettle() went out, finishSettle() not yet
    qint64 settledAtUs_ = 0;      ///< the frame in which the fingertips came to rest
    int estopSeq_ = -1;
    /// A COMMAND went out and no ESTOP released it that the user asked for or
    /// the hand acknowledged: the hand may still apply it (spec: HELLO and
    /// HEARTBEAT do not cancel a COMMAND).
    bool handMayHoldCommand_ = false;
    std::uint8_t lastStatus_ = 0;
    bool forcesAnnounced_ =
        false;  ///< "commanding forces" said since the approach or the last withheld notice
    bool forcesSinceApproach_ = false;  ///< a COMMAND with forces went out since the approach began
    bool lineStalled_ =
        false;  ///< COMMANDs are being skipped: the line is not draining (said once per stall)
    bool tipsRefused_ =
        false;  ///< the last TELEMETRY had a non-finite fingertip (said once per run)
    mutable LinkStats stats_;
};

}  // namespace trigrasp::hw
