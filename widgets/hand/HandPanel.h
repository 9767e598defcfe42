// The hand link panel: choose a port, baud and rate, connect, stream, stop
// in an emergency (the large button or Esc), watch the link statistics and
// the hand's status, and choose whether the object follows the hand or the
// dragged object drives it. The session and the teleoperation loop run on
// a hw::LinkThread of their own: this panel only posts the user's actions
// to it and shows its snapshots, so nothing on the GUI thread (painting,
// dialogs, a busy slot) delays a frame to the hand. Every hand value shown
// carries its age and is greyed out once it is older than kStaleMs.
#pragma once

#include <Eigen/Geometry>
#include <QWidget>
#include <memory>
#include <optional>

#include "hw/link/LinkThread.h"

class QComboBox;
class QLabel;
class QPlainTextEdit;
class QPushButton;
class QSpinBox;
class QTimer;

namespace trigrasp::widgets {

class HandPanel : public QWidget {
    Q_OBJECT
public:
    /// Past this age without TELEMETRY a shown hand value is greyed out and says how old it is.
    static constexpr int kStaleMs = 250;

    explicit HandPanel(QWidget* parent = nullptr);
    ~HandPanel() override;

    /// The grasp to teleoperate (the same GraspTracker setup as the viewport),
    /// used on the link thread from here on. Replacing it closes a running
    /// session first (ESTOP when commanding). nullptr disables connecting.
    void setTeleopLoop(std::shared_ptr<hw::TeleopLoop> loop);
    /// The hand the DYNAMIXEL backend drives: the scene's *.hand.json (with
    /// its "servos") and where the scene puts its base (none: palm down
    /// above the contacts). An empty path: the scene has no hand.
    void setServoHand(const QString& handFile,
                      const std::optional<Eigen::Isometry3d>& worldFromHand);
    /// The protocol Connect speaks (the Backend field).
    hw::LinkBackendKind backend() const;
    void setBackend(hw::LinkBackendKind kind);
    bool hasTeleopLoop() const { return hasLoop_; }
    hw::TeleopMode mode() const;
    /// Connect pressed and not yet undone (Disconnect, a failed open, a new grasp).
    bool connected() const { return connected_; }
    /// The link thread's newest view of the hand (taken now).
    const hw::HandSnapshot& snapshot();
    hw::SessionState state() { return snapshot().state; }
    /// Fills in port and baud and connects, as Connect does; with stream,
    /// approaches and streams once the hand answers (trigrasp --connect).
    void connectTo(const QString& port, int baud, bool stream);
    /// What a lost link means right now (the banner's and status bar's text), or empty.
    QString alarm() const { return alarm_; }

public slots:
    /// Drive mode: objectNow = driven * objectInitial (hand frame), from the viewport drag.
    void setDrivenDisplacement(const Eigen::Isometry3d& driven);
    /// Sends ESTOP now (also on Esc anywhere in the application).
    void emergencyStop();
    void refreshPorts();

signals:
    void modeChanged(trigrasp::hw::TeleopMode mode);
    /// Follow-hand mode: the object displacement the hand's fingertips imply
    /// (objectNow = displacement * objectInitial), at most about 60 times a second.
    void objectDisplacementFromHand(const Eigen::Isometry3d& displacement);
    /// Each new TELEMETRY the GUI thread picked up, for plots.
    void telemetryReceived(const trigrasp::hw::Telemetry& t);
    /// The link was lost or is held after a loss (text for a banner and the
    /// status bar), or is fine again (empty). Emitted when the text changes.
    void alarmChanged(const QString& text);
    /// Connect was pressed: the last moment to call setServoHand() for it.
    void connecting();

protected:
    void changeEvent(QEvent* e) override;

private:
    void buildUi();
    void retranslate();
    void toggleConnect();
    void open(bool streamOnConnect);
    void startStreaming();
    void poll();
    void pushInput();
    void onNotice(hw::NoticeLevel level, const QString& text);
    void updateRateLimit();
    void updateStatus();
    void updateAlarm();
    void updateButtons();
    int baud() const;

    std::unique_ptr<hw::LinkThread> link_;
    QString servoHand_;  ///< the scene's hand file, for the DYNAMIXEL backend
    std::optional<Eigen::Isometry3d> servoMount_;
    bool hasLoop_ = false;
    bool connected_ = false;
    QString withheldText_;
    QString alarm_;
    Eigen::Isometry3d driven_ = Eigen::Isometry3d::Identity();
    std::uint64_t telemetrySeen_ = 0;
    qint64 lastPoseEmitUs_ = 0;
    QLabel* backendLabel_ = nullptr;
    QComboBox* backend_ = nullptr;
    QLabel* portLabel_ = nullptr;
    QLabel* baudLabel_ = nullptr;
    QLabel* rateLabel_ = nullptr;
    QLabel* modeLabel_ = nullptr;
    QComboBox* port_ = nullptr;
    QComboBox* baud_ = nullptr;
    QSpinBox* rate_ = nullptr;
    QLabel* rateLimit_ = nullptr;
    QComboBox* mode_ = nullptr;
    QPushButton* refresh_ = nullptr;
    QPushButton* connect_ = nullptr;
    QPushButton* stream_ = nullptr;
    QPushButton* estop_ = nullptr;
    QLabel* state_ = nullptr;
    QLabel* handStatus_ = nullptr;
    QLabel* linkStats_ = nullptr;
    QLabel* forces_ = nullptr;
    QPlainTextEdit* log_ = nullptr;
    QTimer* pollTimer_ = nullptr;
    QTimer* statusTimer_ = nullptr;
};

}  // namespace trigrasp::widgets
