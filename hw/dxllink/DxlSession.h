// The DYNAMIXEL backend's bus session (docs/dynamixel.md): connects to every
// servo the hand file names, then runs the frames that turn the grasp into
// joint goals.
//
// Connecting, for each servo in turn: PING (the model number must be the
// hand file's), Torque Enable(64) 0, Bus Watchdog(98) 0 (clears an earlier
// watchdog error), Return Delay Time(9) 0, Operating Mode(11), Hardware Error
// Status(70) (must be 0), Current Limit(38), Profile Acceleration and
// Velocity(108, 112), Present Position(132); then for each servo a goal of
// where it is, Bus Watchdog(98) 5 (100 ms) and Torque Enable(64) 1. A
// step without an answer is sent 3 times, 20 ms apart, then connecting
// starts again 500 ms later.
//
// Each frame: a SYNC READ of Present Current to Present Position
// (126..135). When every status is in, the measured joint values go through
// forward kinematics to TELEMETRY for the command source (approach, settle,
// stream as with the TriGrasp backend), its targets and forces through
// GoalPlanner, and one SYNC WRITE of Goal Current to Goal Position (102..119)
// goes out at once. A frame whose statuses are still coming when the next
// one is due (none in yet, or the last one just in) delays it: the next SYNC
// READ goes out as soon as they are in. One whose statuses stopped coming
// with some missing, or are not all in after a period or kStatusDeadlineMs,
// whichever is longer, is planned with the positions it has and its missing
// statuses are counted.
//
// Safety: a status with the alert bit stops force commands (positions only)
// and its Hardware Error Status is read and shown with the servo's ID and
// joint. A servo missing from 3 frames in a row, or 100 ms without a complete
// frame, stops all goals and connecting starts again by itself. close() and
// emergencyStop(): goal current 0 for every servo, Torque Enable 0 for every
// servo (a SYNC WRITE, then one WRITE each), then (close) the port closes.
#pragma once

#include <QObject>
#include <QTimer>
#include <vector>

#include "hw/dxllink/DxlPort.h"
#include "hw/dxllink/GoalPlanner.h"
#include "hw/link/CommandSource.h"
#include "hw/link/LinkStats.h"
#include "hw/link/Session.h"  // NoticeLevel

namespace trigrasp::hw {

struct DxlConfig {
    QString port;
    int baud = 1000000;
    int rateHz = 100;
    std::uint8_t operatingMode = dxl::opmode::CurrentBasedPosition;
    double approachToleranceM = 0.002;
    double settleToleranceM = 0.00005;
    int approachTimeoutMs = 5000;
    /// The window's way: once the servos are set up (at first and after
    /// every reconnection) they hold, torque on and read every frame but
    /// given no goal, until stream(). A bus that came back may be another
    /// hand, or the same one with the object gone. false (the CLI's way):
    /// the approach begins as soon as the servos are ready.
    bool holdUntilStream = false;
};

enum class DxlState {
    Closed,
    Connecting,
    Approaching,
    Settling,
    Streaming,
    Holding,
    Reconnecting,
    Stopped
};

struct DxlStats {
    std::uint64_t syncReads = 0, syncWrites = 0, forceFrames = 0, positionFrames = 0;
    std::uint64_t statuses = 0, missingStatuses = 0, incompleteFrames = 0, errorStatuses = 0;
    std::uint64_t hardwareErrors = 0, reconnects = 0, withheld = 0, unreached = 0;
    std::uint64_t setupRetries = 0;  ///< setup steps sent again for want of an answer
    std::uint64_t lateFrames = 0;    ///< frames whose statuses came in after the next was due
    LatencyWindow replyToWriteUs;    ///< last SYNC READ status received -> SYNC WRITE written
};

/// What one frame measured and sent, for the log (after its SYNC WRITE went out).
struct DxlFrame {
    qint64 hostUs = 0;
    Telemetry measured;  ///< fingertips from forward kinematics
    Command command;     ///< targets, and forces when forces is set
    bool forces = false;
    int count = 0;
    std::array<double, kMaxServos> jointRad{};
    std::array<double, kMaxServos> goalCurrentA{};
    std::array<double, kMaxServos> presentCurrentA{};
};

class DxlSession : public QObject {
    Q_OBJECT
public:
    static constexpr int kStepTimeoutMs = 20;
    static constexpr int kStepAttempts = 3;
    static constexpr int kRetryMs = 500;
    static constexpr int kMissingFrames = 3;
    static constexpr int kMissingMs = 100;
    /// A frame's statuses are missing when not in after this long (or a
    /// period, if longer): 9 statuses take 2 ms at 1 Mbaud, a loaded host
    /// may take 10 more to read them.
    static constexpr int kStatusDeadlineMs = 20;
    /// Verdict codes of this session: a target out of reach, and (minus the
    /// servo's index) a current over its limit.
    static constexpr int kUnreached = -100;
    static constexpr int kOverCurrent = -101;

    /// servos and kinematics outlive the session; servos in bus order.
    DxlSession(CommandSource& source, const ServoKinematics& kinematics,
               const std::vector<ServoChannel>& servos, QObject* parent = nullptr);
    ~DxlSession() override;

    /// Checks the configuration and opens the port; false with a notice when it cannot.
    bool start(const DxlConfig& config);
    void emergencyStop();
    void close();
    /// Connects again after emergencyStop() (or a failed approach).
    void restart();
    /// From holding: the approach, then forces. After an E-stop: connects
    /// again and then approaches. While connecting: approaches once ready.
    void stream();

    DxlState state() const { return state_; }
    const DxlStats& stats() const { return stats_; }
    const dxl::DecoderStats& decoderStats() const { return port_.decoderStats(); }
    const Verdict& withheld() const { return withheld_; }
    const DxlFrame& lastFrame() const { return frame_; }
    /// The fingertips of the last complete SYNC READ (forward kinematics),
    /// with its host time in tUs; frames measured so far.
    const Telemetry& lastMeasured() const { return telemetry_; }
    qint64 lastMeasuredUs() const { return lastCompleteUs_; }
    std::uint64_t framesMeasured() const { return framesMeasured_; }
    /// Holding after the bus was lost and came back (stream() again to go on).
    bool heldAfterLoss() const { return heldAfterLoss_; }
    int rateHz() const { return config_.rateHz; }
    static QString stateName(DxlState s);
    /// "servo 4 (joint index_1)"
    QString servoName(int servo) const;

signals:
    void stateChanged(trigrasp::hw::DxlState s);
    void notice(trigrasp::hw::NoticeLevel level, const QString& text);
    void frameWritten(const trigrasp::hw::DxlFrame& f);
    /// A SYNC READ came back whole (holding too): lastMeasured() is new.
    void measured();
    void approachFailed();
    /// The first connection failed (it is tried again every 500 ms).
    void firstConnectFailed(const QString& why);

private:
    enum class Step : std::uint8_t {
        Ping,
        TorqueOff,
        WatchdogClear,
        ReturnDelay,
        Mode,
        ReadHwError,
        ReadLimit,
        ReadProfile,
        ReadPosition,
        Goal,
        WatchdogSet,
        TorqueOn,
        Done
    };
    // Connecting (DxlConnect.cpp)
    void beginConnect();
    void sendStep();
    void onStepStatus(const dxl::Packet& p);
    void onStepTimeout();
    void nextStep();
    void connectFailed(const QString& why);
    void connected();
    void beginApproach();
    bool writeByte(std::uint8_t id, std::uint16_t address, std::uint8_t value);
    void relax(bool closing);
    // Frames (DxlFrames.cpp)
    void onPacket(const dxl::Packet& p, qint64 receivedUs);
    void frameTick();
    void onFrameStatus(const dxl::Packet& p, qint64 receivedUs);
    void finishFrame(qint64 nowUs);
    void targetsAndForces(qint64 nowUs, bool& withForces);
    void writeGoals(qint64 nowUs);
    qint64 statusDeadlineUs() const;
    void reportAlert(int servo, std::uint8_t hwError);
    void lose(const QString& why);
    void setState(DxlState s);
    void say(NoticeLevel level, const QString& text);
    void sayWithheld(const Verdict& v, const QString& why);
    int servoOfId(std::uint8_t id) const;

    CommandSource& source_;
    const ServoKinematics& kin_;
    const std::vector<ServoChannel>& servos_;
    GoalPlanner planner_;
    DxlPort port_;
    QTimer frameTimer_;
    QTimer stepTimer_;
    QTimer retryTimer_;
    DxlConfig config_;
    DxlState state_ = DxlState::Closed;
    DxlStats stats_;
    Verdict withheld_;
    QString withheldText_;
    // connecting
    int stepServo_ = 0;
    Step step_ = Step::Ping;
    int stepAttempt_ = 0;
    bool firstConnect_ = true;
    bool streamAsked_ = false;  ///< holdUntilStream: stream() came while connecting
    bool heldAfterLoss_ = false;
    std::uint64_t framesMeasured_ = 0;
    // per servo
    std::array<std::uint16_t, kMaxServos> servoLimit_{};
    std::array<std::uint32_t, kMaxServos> profileAcc_{}, profileVel_{};
    std::array<std::int32_t, kMaxServos> ticks_{};
    std::array<std::int16_t, kMaxServos> presentUnits_{};
    std::array<bool, kMaxServos> got_{};
    std::array<int, kMaxServos> missedInRow_{};
    std::array<std::uint8_t, kMaxServos> idList_{};
    // frames
    bool awaiting_ = false;
    bool owed_ = false;  ///< a frame tick came while the last frame's statuses were still coming
    qint64 readSentUs_ = 0;
    int received_ = 0;
    qint64 lastReplyUs_ = 0;
    qint64 lastCompleteUs_ = 0;
    qint64 approachStartUs_ = 0;
    bool faulted_ = false;  ///< a hardware error: positions only until restart()
    int alertServo_ = -1;   ///< Hardware Error Status to read after this frame's SYNC WRITE
    bool readingHwError_ = false;
    std::array<double, kMaxServos> q_{};
    grasp::Triple tips_{};
    Floats9 previousTips_{};
    bool havePrevious_ = false;
    JointGoals goals_;
    DxlFrame frame_;
    Telemetry telemetry_;
    Command command_;
};

}  // namespace trigrasp::hw
