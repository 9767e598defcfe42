// The hand panel's DYNAMIXEL backend on its link thread against
// trigrasp-dxlsim's nine servos of the bundled hand, placed palm down above
// the box's grasp: Connect sets the servos up and holds (frames read, no goal
// written), Stream approaches and sends forces, Disconnect sets every goal
// current to 0 and torque off. A scene without a hand cannot connect.
#include <QComboBox>
#include <QLabel>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QTest>

#include "BoxGrasp.h"
#include "ServoSetupChecks.h"
#include "SimProcess.h"
#include "hand/HandPanel.h"

using namespace trigrasp;
using hw::SessionState;

namespace {

const QString kHand = QStringLiteral(TRIGRASP_SOURCE_DIR "/assets/hands/trihand.hand.json");

/// The bundled hand's servos: XM430-W210 on the yaw joints (IDs 1, 4, 7), XM430-W350 elsewhere.
QStringList busArgs() {
    QStringList a{"--pty"};
    for (int id = 1; id <= 9; ++id)
        a << "--servo" << QString("%1:%2").arg(id).arg(id % 3 == 1 ? "XM430-W210" : "XM430-W350");
    return a;
}

void useDynamixel(widgets::HandPanel& panel) {
    panel.setTeleopLoop(std::make_shared<hw::TeleopLoop>(boxGraspSpec(), boxLoad()));
    panel.setServoHand(kHand, std::nullopt);
    panel.setBackend(hw::LinkBackendKind::Dynamixel);
    auto* mode = panel.findChild<QComboBox*>("handMode");
    mode->setCurrentIndex(mode->findData(int(hw::TeleopMode::Drive)));
}

}  // namespace

class TestDxlPanel : public QObject {
    Q_OBJECT
private slots:
    void connectHoldsUntilStream() {
        SimProcess sim("trigrasp-dxlsim");
        const QString pty = sim.start(busArgs());
        QVERIFY(!pty.isEmpty());
        widgets::HandPanel panel;
        useDynamixel(panel);
        panel.connectTo(pty, 1000000, false);
        QTRY_COMPARE_WITH_TIMEOUT(panel.state(), SessionState::Holding, 5000);
        QCOMPARE(panel.snapshot().backend, hw::LinkBackendKind::Dynamixel);
        const std::uint64_t before = panel.snapshot().telemetryCount;
        QTest::qWait(500);
        // Holding: the servos are read every frame, and nothing commands them.
        QCOMPARE(panel.state(), SessionState::Holding);
        QVERIFY(!panel.snapshot().commanding);
        QVERIFY2(panel.snapshot().telemetryCount > before + 10,
                 qPrintable(QString("%1 frames read while holding")
                                .arg(panel.snapshot().telemetryCount - before)));
        panel.connectTo(pty, 1000000, false);  // connected already: nothing happens
        QTest::mouseClick(panel.findChild<QPushButton*>("handConnect"), Qt::LeftButton);
        QTRY_VERIFY_WITH_TIMEOUT(!panel.snapshot().sessionOpen, 3000);  // the port is closed
        const auto c = sim.stop();
        compareSafeServoSetup(c);
        if (QTest::currentTestFailed()) return;
        // Only the close's two: goal current 0, then torque off.
        QCOMPARE(c.value("sync_writes"), 2);
        QCOMPARE(c.value("torque_on_at_exit"), 0);
    }

    void streamSendsForcesAndDisconnectRelaxes() {
        SimProcess sim("trigrasp-dxlsim");
        const QString pty = sim.start(busArgs());
        widgets::HandPanel panel;
        useDynamixel(panel);
        panel.connectTo(pty, 1000000, true);
        QTRY_COMPARE_WITH_TIMEOUT(panel.state(), SessionState::Streaming, 10000);
        QTRY_VERIFY_WITH_TIMEOUT(panel.snapshot().counters.commandsSent > 50, 3000);
        QVERIFY(panel.snapshot().commanding);
        // No hand name or force limit of its own on a servo bus: none is shown.
        auto labelWith = [&](const QString& text) {
            for (QLabel* l : panel.findChildren<QLabel*>())
                if (l->text().contains(text)) return true;
            return false;
        };
        QTRY_VERIFY_WITH_TIMEOUT(labelWith("Servo bus: each joint's force bounded"), 1000);
        QVERIFY(labelWith("status: commanding forces"));
        QVERIFY(!labelWith("max force"));
        const auto log = panel.findChild<QPlainTextEdit*>()->toPlainText();
        QVERIFY2(log.contains("servo(s) ready"), qPrintable(log));
        QTest::mouseClick(panel.findChild<QPushButton*>("handConnect"), Qt::LeftButton);
        QTRY_VERIFY_WITH_TIMEOUT(!panel.snapshot().sessionOpen, 3000);  // the port is closed
        const auto c = sim.stop();
        QCOMPARE(c.value("goal_current_over_limit"), 0);
        QCOMPARE(c.value("torque_on_at_exit"), 0);
        QVERIFY(c.value("sync_writes") > 50);
    }

    /// The bus stops answering for 400 ms while streaming: the goals stop, the
    /// servos are set up again when it answers, and they hold, with no force,
    /// until Stream (the bus that answers may be another hand).
    void aBusThatComesBackHoldsUntilStream() {
        SimProcess sim("trigrasp-dxlsim");
        const QString pty =
            sim.start(busArgs() + QStringList{"--mute-at", "4", "--mute-ms", "400"});
        widgets::HandPanel panel;
        useDynamixel(panel);
        panel.connectTo(pty, 1000000, true);
        QTRY_COMPARE_WITH_TIMEOUT(panel.state(), SessionState::Streaming, 4000);
        QTRY_COMPARE_WITH_TIMEOUT(panel.state(), SessionState::Reconnecting, 4000);
        QTRY_COMPARE_WITH_TIMEOUT(panel.state(), SessionState::Holding, 4000);
        QVERIFY(panel.snapshot().heldAfterLoss);
        const std::uint64_t forceFrames = panel.snapshot().counters.commandsSent;
        QTest::qWait(500);
        QCOMPARE(panel.state(), SessionState::Holding);
        QCOMPARE(panel.snapshot().counters.commandsSent, forceFrames);
        QCOMPARE(panel.snapshot().counters.reconnects, std::uint64_t(1));
        const auto log = panel.findChild<QPlainTextEdit*>()->toPlainText();
        QVERIFY2(log.contains("the servos are back; press Stream"), qPrintable(log));
        QTest::mouseClick(panel.findChild<QPushButton*>("handConnect"), Qt::LeftButton);
        QTRY_VERIFY_WITH_TIMEOUT(!panel.snapshot().sessionOpen, 3000);  // the port is closed
        QCOMPARE(sim.stop().value("torque_on_at_exit"), 0);
    }

    void aSceneWithoutAHandCannotConnect() {
        widgets::HandPanel panel;
        useDynamixel(panel);
        panel.setServoHand(QString(), std::nullopt);
        panel.connectTo(QStringLiteral("/dev/null"), 1000000, false);
        QVERIFY(!panel.connected());
        QVERIFY(
            panel.findChild<QPlainTextEdit*>()->toPlainText().contains("the scene has no hand"));
    }
};

QTEST_MAIN(TestDxlPanel)
#include "tst_hw_dxl_panel.moc"
