#include "hand/HandPanel.h"

#include "hw/codec/Throughput.h"
#include "hw/link/Clock.h"

#include <QComboBox>
#include <QEvent>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QSerialPortInfo>
#include <QShortcut>
#include <QSpinBox>
#include <QTimer>
#include <QVBoxLayout>

namespace trigrasp::widgets {

HandPanel::HandPanel(QWidget* parent) : QWidget(parent) {
    buildUi();
    refreshPorts();
    retranslate();
}

void HandPanel::changeEvent(QEvent* e) {
    if (e->type() == QEvent::LanguageChange) retranslate();
    QWidget::changeEvent(e);
}

void HandPanel::retranslate() {
    port_->setToolTip(tr("Serial port of the hand, or a path such as /dev/pts/3"));
    refresh_->setText(tr("Refresh"));
    //: Hz: commands per second sent to the hand.
    rate_->setSuffix(tr(" Hz"));
    //: Follow hand: the object's pose is computed from the hand's measured fingertips.
    mode_->setItemText(mode_->findData(int(hw::TeleopMode::FollowHand)), tr("Follow hand"));
    //: Drive: the object dragged in the viewport sets the fingertip targets.
    mode_->setItemText(mode_->findData(int(hw::TeleopMode::Drive)), tr("Drive"));
    stream_->setText(tr("Stream"));
    stream_->setToolTip(tr("Approach the planned grasp, then stream fingertip forces"));
    estop_->setText(tr("EMERGENCY STOP (Esc)"));
    estop_->setToolTip(tr("Sends ESTOP: the hand relaxes every finger at once"));
    portLabel_->setText(tr("Port"));
    baudLabel_->setText(tr("Baud"));
    rateLabel_->setText(tr("Rate"));
    modeLabel_->setText(tr("Mode"));
    updateRateLimit();
    updateButtons();  // the connect button's text
    updateStatus();
}

HandPanel::~HandPanel() { session_.reset(); }  // ESTOP when still commanding

void HandPanel::buildUi() {
    port_ = new QComboBox(this);
    port_->setEditable(true);  // a pseudo-terminal path can be typed in
    refresh_ = new QPushButton(this);
    connect(refresh_, &QPushButton::clicked, this, &HandPanel::refreshPorts);
    auto* portRow = new QHBoxLayout;
    portRow->addWidget(port_, 1);
    portRow->addWidget(refresh_);

    baud_ = new QComboBox(this);
    baud_->setEditable(true);
    for (int b : {115200, 230400, 460800, 921600, 1000000, 2000000, 4000000}) baud_->addItem(QString::number(b));
    connect(baud_, &QComboBox::currentTextChanged, this, &HandPanel::updateRateLimit);

    rate_ = new QSpinBox(this);
    rate_->setRange(1, 5000);
    rate_->setValue(100);
    connect(rate_, &QSpinBox::valueChanged, this, &HandPanel::updateRateLimit);
    rateLimit_ = new QLabel(this);

    mode_ = new QComboBox(this);
    mode_->addItem(QString(), int(hw::TeleopMode::FollowHand));
    mode_->addItem(QString(), int(hw::TeleopMode::Drive));
    connect(mode_, &QComboBox::currentIndexChanged, this, [this] {
        if (loop_) loop_->setMode(mode());
        emit modeChanged(mode());
    });

    connect_ = new QPushButton(this);
    connect(connect_, &QPushButton::clicked, this, &HandPanel::toggleConnect);
    stream_ = new QPushButton(this);
    connect(stream_, &QPushButton::clicked, this, &HandPanel::startStreaming);
    auto* buttons = new QHBoxLayout;
    buttons->addWidget(connect_);
    buttons->addWidget(stream_);

    estop_ = new QPushButton(this);
    estop_->setMinimumHeight(72);
    estop_->setStyleSheet("QPushButton { background: #c62828; color: white; font-size: 20px; font-weight: bold; }");
    connect(estop_, &QPushButton::clicked, this, &HandPanel::emergencyStop);
    auto* esc = new QShortcut(QKeySequence(Qt::Key_Escape), this);
    esc->setContext(Qt::ApplicationShortcut);
    connect(esc, &QShortcut::activated, this, &HandPanel::emergencyStop);

    state_ = new QLabel(this);
    handStatus_ = new QLabel(this);
    linkStats_ = new QLabel(this);
    forces_ = new QLabel(this);
    for (QLabel* l : {state_, handStatus_, linkStats_, forces_}) {
        l->setWordWrap(true);
        l->setTextInteractionFlags(Qt::TextSelectableByMouse);
    }
    log_ = new QPlainTextEdit(this);
    log_->setReadOnly(true);
    log_->setMaximumBlockCount(300);

    auto* form = new QFormLayout;
    portLabel_ = new QLabel(this);
    baudLabel_ = new QLabel(this);
    rateLabel_ = new QLabel(this);
    modeLabel_ = new QLabel(this);
    portLabel_->setBuddy(port_);
    baudLabel_->setBuddy(baud_);
    rateLabel_->setBuddy(rate_);
    modeLabel_->setBuddy(mode_);
    form->addRow(portLabel_, portRow);
    form->addRow(baudLabel_, baud_);
    form->addRow(rateLabel_, rate_);
    form->addRow(QString(), rateLimit_);
    form->addRow(modeLabel_, mode_);
    auto* layout = new QVBoxLayout(this);
    layout->addLayout(form);
    layout->addLayout(buttons);
    layout->addWidget(estop_);
    layout->addWidget(state_);
    layout->addWidget(handStatus_);
    layout->addWidget(forces_);
    layout->addWidget(linkStats_);
    layout->addWidget(log_, 1);

    statusTimer_ = new QTimer(this);
    connect(statusTimer_, &QTimer::timeout, this, &HandPanel::updateStatus);
    statusTimer_->start(200);
}

void HandPanel::setTeleopLoop(hw::TeleopLoop* loop) {
    session_.reset();
    loop_ = loop;
    if (loop_) loop_->setMode(mode());
    updateButtons();
    updateStatus();
}

hw::TeleopMode HandPanel::mode() const { return static_cast<hw::TeleopMode>(mode_->currentData().toInt()); }

void HandPanel::setDrivenDisplacement(const Eigen::Isometry3d& driven) {
    if (loop_) loop_->setDrivenDisplacement(driven);
}

void HandPanel::refreshPorts() {
    const QString current = port_->currentText();
    port_->clear();
    for (const QSerialPortInfo& info : QSerialPortInfo::availablePorts())
        port_->addItem(info.systemLocation(), info.systemLocation());
    port_->setCurrentText(current.isEmpty() && port_->count() > 0 ? port_->itemText(0) : current);
}

int HandPanel::baud() const { return baud_->currentText().toInt(); }

void HandPanel::updateRateLimit() {
    const hw::RateChoice c = hw::chooseRate(rate_->value(), baud());
    rateLimit_->setText(c.capped
                            //: 84 bytes is one COMMAND frame on the wire; 10 bits per byte with start and stop bits.
                            ? tr("At %1 baud the line carries at most %2 commands/s (84-byte frames, "
                                 "10 bits per byte): %3 Hz will be lowered to %2 Hz.")
                                  .arg(baud())
                                  .arg(c.maxRateHz)
                                  .arg(rate_->value())
                            : tr("At %1 baud the line carries up to %2 commands/s.").arg(baud()).arg(c.maxRateHz));
}

void HandPanel::toggleConnect() {
    if (session_) {
        session_.reset();  // ESTOP first when commanding, then close
        updateButtons();
        return;
    }
    if (!loop_) return;
    session_ = std::make_unique<hw::Session>(*loop_);
    connect(session_.get(), &hw::Session::notice, this, &HandPanel::onNotice);
    connect(session_.get(), &hw::Session::telemetryReceived, this, &HandPanel::onTelemetry);
    connect(session_.get(), &hw::Session::stateChanged, this, &HandPanel::updateButtons);
    hw::SessionConfig config;
    config.port = port_->currentText().trimmed();
    config.baud = baud();
    config.rateHz = rate_->value();
    config.streamOnConnect = false;
    if (!session_->start(config)) session_.reset();
    updateButtons();
}

void HandPanel::startStreaming() {
    if (session_) session_->stream();
}

void HandPanel::emergencyStop() {
    if (session_)
        session_->emergencyStop();
    else
        onNotice(hw::NoticeLevel::Warning, tr("emergency stop: not connected, nothing was sent"));
    updateButtons();
}

void HandPanel::onTelemetry(const hw::Telemetry& t, qint64 receivedUs) {
    emit telemetryReceived(t);
    if (!loop_ || mode() != hw::TeleopMode::FollowHand || receivedUs - lastPoseEmitUs_ < 16'000) return;
    lastPoseEmitUs_ = receivedUs;
    const auto& d = loop_->solution().displacement;
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.linear() = d.rotation;
    pose.translation() = d.translation;
    emit objectDisplacementFromHand(pose);
}

void HandPanel::onNotice(hw::NoticeLevel level, const QString& text) {
    const QString prefix = level == hw::NoticeLevel::Error     ? tr("Error: ")
                           : level == hw::NoticeLevel::Warning ? tr("Warning: ")
                                                               : QString();
    log_->appendPlainText(prefix + text);
}

void HandPanel::updateButtons() {
    const bool connected = session_ && session_->state() != hw::SessionState::Closed;
    connect_->setText(connected ? tr("Disconnect") : tr("Connect"));
    connect_->setEnabled(loop_ != nullptr);
    stream_->setEnabled(connected && !session_->commanding());
    port_->setEnabled(!connected);
    baud_->setEnabled(!connected);
    rate_->setEnabled(!connected);
    refresh_->setEnabled(!connected);
}

}  // namespace trigrasp::widgets
