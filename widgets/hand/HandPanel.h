// The hand link panel: choose a port, baud and rate, connect, stream, stop
// in an emergency (the large button or Esc), watch the link statistics and
// the hand's status, and choose whether the object follows the hand or the
// dragged object drives it. The panel runs a hw::Session over a
// hw::TeleopLoop that the application owns.
#pragma once

#include "hw/link/Session.h"
#include "hw/teleop/TeleopLoop.h"

#include <Eigen/Geometry>
#include <QWidget>
#include <memory>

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
    explicit HandPanel(QWidget* parent = nullptr);
    ~HandPanel() override;

    /// The grasp to teleoperate (the same GraspTracker setup as the viewport).
    /// Replacing it closes a running session first (ESTOP when commanding).
    /// nullptr disables connecting. The loop must outlive its use here.
    void setTeleopLoop(hw::TeleopLoop* loop);
    hw::TeleopLoop* teleopLoop() const { return loop_; }
    /// The running session, or nullptr.
    hw::Session* session() const { return session_.get(); }
    hw::TeleopMode mode() const;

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
    /// Every TELEMETRY frame, for plots.
    void telemetryReceived(const trigrasp::hw::Telemetry& t);

protected:
    void changeEvent(QEvent* e) override;

private:
    void buildUi();
    void retranslate();
    void toggleConnect();
    void startStreaming();
    void onTelemetry(const hw::Telemetry& t, qint64 receivedUs);
    void onNotice(hw::NoticeLevel level, const QString& text);
    void updateRateLimit();
    void updateStatus();
    void updateButtons();
    int baud() const;

    hw::TeleopLoop* loop_ = nullptr;
    std::unique_ptr<hw::Session> session_;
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
    QTimer* statusTimer_ = nullptr;
    qint64 lastPoseEmitUs_ = 0;
};

}  // namespace trigrasp::widgets
