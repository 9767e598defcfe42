#include "hand/HandPanel.h"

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

#include "hw/codec/Throughput.h"
#include "hw/dxlhand/DxlBackend.h"

namespace trigrasp::widgets {

HandPanel::HandPanel(QWidget* parent) : QWidget(parent), link_(std::make_unique<hw::LinkThread>()) {
    connect(link_.get(), &hw::LinkThread::notice, this, &HandPanel::onNotice);
    connect(link_.get(), &hw::LinkThread::stateChanged, this, [this] {
        poll();
        updateButtons();
        updateStatus();
    });
    connect(link_.get(), &hw::LinkThread::withheldExplained, this,
            [this](const QString& text) { withheldText_ = text; });
    connect(link_.get(), &hw::LinkThread::closed, this, [this] {
        connected_ = false;
        updateButtons();
        updateStatus();
    });
    buildUi();
    refreshPorts();
    retranslate();
}

void HandPanel::changeEvent(QEvent* e) {
    if (e->type() == QEvent::LanguageChange) retranslate();
    QWidget::changeEvent(e);
}

void HandPanel::retranslate() {
    backendLabel_->setText(tr("Backend"));
    //: The hand has its own controller and speaks TriGrasp's protocol (docs/protocol.md).
    backend_->setItemText(0, tr("TriGrasp protocol"));
    //: The hand is a bus of DYNAMIXEL servos driven directly (docs/dynamixel.md).
    backend_->setItemText(1, tr("DYNAMIXEL servo bus"));
    backend_->setToolTip(
        tr("How the hand is driven: its own controller over the TriGrasp "
           "protocol, or the DYNAMIXEL servos of the scene's hand file, "
           "with joint positions and currents from the grasp"));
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

HandPanel::~HandPanel() { link_.reset(); }  // ESTOP when still commanding, then the thread ends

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
    for (int b : {115200, 230400, 460800, 921600, 1000000, 2000000, 4000000})
        baud_->addItem(QString::number(b));
    connect(baud_, &QComboBox::currentTextChanged, this, &HandPanel::updateRateLimit);

    rate_ = new QSpinBox(this);
    rate_->setRange(1, 5000);
    rate_->setValue(100);
    connect(rate_, &QSpinBox::valueChanged, this, &HandPanel::updateRateLimit);
    rateLimit_ = new QLabel(this);

    mode_ = new QComboBox(this);
    mode_->setObjectName(QStringLiteral("handMode"));
    mode_->addItem(QString(), int(hw::TeleopMode::FollowHand));
    mode_->addItem(QString(), int(hw::TeleopMode::Drive));
    connect(mode_, &QComboBox::currentIndexChanged, this, [this] {
        pushInput();
        emit modeChanged(mode());
    });

    // After the port, baud and mode fields (their order among the children is kept).
    backend_ = new QComboBox(this);
    backend_->setObjectName(QStringLiteral("handBackend"));
    backend_->addItem(QString(), int(hw::LinkBackendKind::TriGrasp));
    backend_->addItem(QString(), int(hw::LinkBackendKind::Dynamixel));
    connect(backend_, &QComboBox::currentIndexChanged, this, &HandPanel::updateRateLimit);

    connect_ = new QPushButton(this);
    connect_->setObjectName(QStringLiteral("handConnect"));
    connect(connect_, &QPushButton::clicked, this, &HandPanel::toggleConnect);
    stream_ = new QPushButton(this);
    connect(stream_, &QPushButton::clicked, this, &HandPanel::startStreaming);
    auto* buttons = new QHBoxLayout;
    buttons->addWidget(connect_);
    buttons->addWidget(stream_);

    estop_ = new QPushButton(this);
    estop_->setMinimumHeight(72);
    estop_->setStyleSheet(
        "QPushButton { background: #c62828; color: white; font-size: 20px; font-weight: bold; }");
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
    backendLabel_ = new QLabel(this);
    backendLabel_->setBuddy(backend_);
    form->addRow(backendLabel_, backend_);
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

    // The GUI's side of the handoff: new TELEMETRY for the plots and the
    // followed pose at the display's pace; the ages and texts ten times a second.
    pollTimer_ = new QTimer(this);
    connect(pollTimer_, &QTimer::timeout, this, &HandPanel::poll);
    pollTimer_->start(16);
    statusTimer_ = new QTimer(this);
    connect(statusTimer_, &QTimer::timeout, this, [this] {
        updateStatus();
        updateAlarm();
    });
    statusTimer_->start(100);
}

void HandPanel::setTeleopLoop(std::shared_ptr<hw::TeleopLoop> loop) {
    hasLoop_ = loop != nullptr;
    pushInput();  // before the loop, so that it starts in the panel's mode
    link_->setSource(std::move(loop));
    connected_ = false;  // a running session is closed by it
    updateButtons();
    updateStatus();
    updateAlarm();
}

hw::TeleopMode HandPanel::mode() const {
    return static_cast<hw::TeleopMode>(mode_->currentData().toInt());
}

void HandPanel::setDrivenDisplacement(const Eigen::Isometry3d& driven) {
    driven_ = driven;
    pushInput();
}

void HandPanel::pushInput() { link_->setInput(mode(), driven_); }

const hw::HandSnapshot& HandPanel::snapshot() {
    // Only takes: the signals go from poll(), on the timer (a caller here may
    // be tearing down what they reach).
    link_->takeSnapshot();
    return link_->snapshot();
}

void HandPanel::poll() {
    const hw::HandSnapshot& s = snapshot();
    if (s.telemetryCount == telemetrySeen_) return;
    telemetrySeen_ = s.telemetryCount;
    if (s.telemetryCount == 0) return;
    emit telemetryReceived(s.telemetry);
    if (!s.hasDisplacement || mode() != hw::TeleopMode::FollowHand ||
        s.telemetryUs - lastPoseEmitUs_ < 16'000)
        return;
    lastPoseEmitUs_ = s.telemetryUs;
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.linear() =
        Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(s.rotation.data());
    pose.translation() = Eigen::Map<const Eigen::Vector3d>(s.translation.data());
    emit objectDisplacementFromHand(pose);
}

void HandPanel::refreshPorts() {
    const QString current = port_->currentText();
    port_->clear();
    for (const QSerialPortInfo& info : QSerialPortInfo::availablePorts())
        port_->addItem(info.systemLocation(), info.systemLocation());
    port_->setCurrentText(current.isEmpty() && port_->count() > 0 ? port_->itemText(0) : current);
}

int HandPanel::baud() const { return baud_->currentText().toInt(); }

hw::LinkBackendKind HandPanel::backend() const {
    return static_cast<hw::LinkBackendKind>(backend_->currentData().toInt());
}

void HandPanel::setBackend(hw::LinkBackendKind kind) {
    backend_->setCurrentIndex(backend_->findData(int(kind)));
}

void HandPanel::setServoHand(const QString& handFile,
                             const std::optional<Eigen::Isometry3d>& worldFromHand) {
    servoHand_ = handFile;
    servoMount_ = worldFromHand;
}

void HandPanel::updateRateLimit() {
    if (backend() == hw::LinkBackendKind::Dynamixel) {
        rateLimit_->setText(
            tr("Each frame: one SYNC READ of every servo's position and current, "
               "and one SYNC WRITE of their goal positions and currents."));
        return;
    }
    const hw::RateChoice c = hw::chooseRate(rate_->value(), baud());
    rateLimit_->setText(
        c.capped
            //: 84 bytes is one COMMAND frame on the wire; 10 bits per byte with start and stop
            //: bits.
            ? tr("At %1 baud the line carries at most %2 commands/s (84-byte frames, "
                 "10 bits per byte): %3 Hz will be lowered to %2 Hz.")
                  .arg(baud())
                  .arg(c.maxRateHz)
                  .arg(rate_->value())
            : tr("At %1 baud the line carries up to %2 commands/s.").arg(baud()).arg(c.maxRateHz));
}

void HandPanel::toggleConnect() {
    if (connected_) {
        link_->close();  // ESTOP first when commanding, then the port is released
        connected_ = false;
        updateButtons();
        return;
    }
    open(false);
}

void HandPanel::open(bool streamOnConnect) {
    if (!hasLoop_ || connected_) return;
    emit connecting();
    if (backend() == hw::LinkBackendKind::Dynamixel) {
        if (servoHand_.isEmpty()) {
            onNotice(hw::NoticeLevel::Error,
                     tr("the scene has no hand: the DYNAMIXEL backend drives the servos its "
                        "hand file names"));
            return;
        }
        hw::DxlLinkConfig config;
        config.bus.port = port_->currentText().trimmed();
        config.bus.baud = baud();
        config.bus.rateHz = rate_->value();
        config.handFile = servoHand_.toStdString();
        config.worldFromHand = servoMount_;
        pushInput();
        link_->open([config](hw::CommandSource& source, const hw::TeleopLoop& loop) {
            return std::unique_ptr<hw::LinkBackend>(
                std::make_unique<hw::DxlBackend>(source, loop, config));
        });
        if (streamOnConnect) link_->stream();  // approaches once the servos are ready
        connected_ = true;                     // until the link thread says closed()
        updateButtons();
        return;
    }
    hw::SessionConfig config;
    config.port = port_->currentText().trimmed();
    config.baud = baud();
    config.rateHz = rate_->value();
    config.streamOnConnect = streamOnConnect;
    pushInput();
    link_->open(config);
    connected_ = true;  // until the link thread says closed()
    updateButtons();
}

void HandPanel::connectTo(const QString& port, int baud, bool stream) {
    port_->setCurrentText(port);
    baud_->setCurrentText(QString::number(baud));
    open(stream);
}

void HandPanel::startStreaming() {
    if (connected_) link_->stream();
}

void HandPanel::emergencyStop() {
    if (connected_)
        link_->emergencyStop();
    else
        onNotice(hw::NoticeLevel::Warning, tr("emergency stop: not connected, nothing was sent"));
    updateButtons();
}

void HandPanel::onNotice(hw::NoticeLevel level, const QString& text) {
    const QString prefix = level == hw::NoticeLevel::Error     ? tr("Error: ")
                           : level == hw::NoticeLevel::Warning ? tr("Warning: ")
                                                               : QString();
    log_->appendPlainText(prefix + text);
}

void HandPanel::updateButtons() {
    const bool connected = connected_;
    const hw::HandSnapshot& s = link_->snapshot();
    connect_->setText(connected ? tr("Disconnect") : tr("Connect"));
    connect_->setEnabled(hasLoop_);
    stream_->setEnabled(connected && s.sessionOpen && !s.commanding);
    backend_->setEnabled(!connected);
    port_->setEnabled(!connected);
    baud_->setEnabled(!connected);
    rate_->setEnabled(!connected);
    refresh_->setEnabled(!connected);
}

}  // namespace trigrasp::widgets
