// The hand panel drives a real session on its link thread against the
// simulator: connect holds, stream approaches and streams, Esc sends ESTOP;
// the port is released on disconnect; after a lost link a new device gets
// no force until Stream; stale hand values are greyed out with their age.
#include <QComboBox>
#include <QLabel>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QRegularExpression>
#include <QSignalSpy>
#include <QSpinBox>
#include <QTemporaryDir>
#include <QTest>

#include "BoxGrasp.h"
#include "SimProcess.h"
#include "hand/HandPanel.h"
#include "hw/link/SerialLink.h"

using namespace trigrasp;
using hw::SessionState;

namespace {

QPushButton* button(QWidget& w, const QString& text) {
    for (QPushButton* b : w.findChildren<QPushButton*>())
        if (b->text().startsWith(text)) return b;
    return nullptr;
}

bool anyLabelContains(QWidget& w, const QString& part) {
    for (QLabel* l : w.findChildren<QLabel*>())
        if (l->text().contains(part)) return true;
    return false;
}

bool anyLabelMatches(QWidget& w, const QRegularExpression& re) {
    for (QLabel* l : w.findChildren<QLabel*>())
        if (re.match(l->text()).hasMatch()) return true;
    return false;
}

QLabel* labelStartingWith(QWidget& w, const QString& start) {
    for (QLabel* l : w.findChildren<QLabel*>())
        if (l->text().startsWith(start)) return l;
    return nullptr;
}

std::shared_ptr<hw::TeleopLoop> boxLoop() {
    return std::make_shared<hw::TeleopLoop>(boxGraspSpec(), boxLoad());
}

QString logText(QWidget& w) { return w.findChild<QPlainTextEdit*>()->toPlainText(); }

/// Waits until the link thread has no session any more (the port is closed).
bool waitClosed(widgets::HandPanel& panel) {
    QElapsedTimer t;
    t.start();
    while (panel.snapshot().sessionOpen && t.elapsed() < 3000) QTest::qWait(10);
    return !panel.snapshot().sessionOpen;
}

/// PANEL, on the box grasp, connected to a new simulator at LINK until it
/// streams, LINGERMS more, then the simulator stopped: its counters.
QMap<QString, qint64> streamOnce(widgets::HandPanel& panel, const QString& link, int lingerMs) {
    panel.setTeleopLoop(boxLoop());
    SimProcess sim;
    [&] {
        QCOMPARE(sim.start({"--pty", "--link", link}), link);
        panel.connectTo(link, 115200, true);
        QTRY_COMPARE_WITH_TIMEOUT(panel.state(), SessionState::Streaming, 3000);
    }();
    if (QTest::currentTestFailed()) return {};
    if (lingerMs > 0) QTest::qWait(lingerMs);
    return sim.stop();
}

}  // namespace

class TestHandPanel : public QObject {
    Q_OBJECT
private slots:
    void rateHintNamesTheCap() {
        widgets::HandPanel panel;
        panel.findChildren<QSpinBox*>().first()->setValue(500);
        QVERIFY(anyLabelContains(panel, "137"));
        QVERIFY(anyLabelContains(panel, "84-byte"));
    }

    void connectStreamAndEscape() {
        SimProcess sim;
        const QString pty = sim.start({"--pty"});
        widgets::HandPanel panel;
        panel.show();
        QVERIFY(QTest::qWaitForWindowExposed(&panel));
        QVERIFY(!button(panel, "Stream")->isEnabled());
        panel.setTeleopLoop(boxLoop());
        panel.findChildren<QComboBox*>().first()->setCurrentText(pty);
        QTest::mouseClick(button(panel, "Connect"), Qt::LeftButton);
        QVERIFY(panel.connected());
        QTRY_COMPARE_WITH_TIMEOUT(panel.state(), SessionState::Holding, 2000);
        QTRY_VERIFY_WITH_TIMEOUT(button(panel, "Stream")->isEnabled(), 1000);
        QTest::mouseClick(button(panel, "Stream"), Qt::LeftButton);
        QTRY_COMPARE_WITH_TIMEOUT(panel.state(), SessionState::Streaming, 3000);
        QTRY_VERIFY_WITH_TIMEOUT(anyLabelContains(panel, "Link at 100 Hz"), 1000);
        // Numbers in the user's locale (they were C-locale: "1.82" in a German window).
        QLocale::setDefault(QLocale(QLocale::German, QLocale::Germany));
        QTRY_VERIFY_WITH_TIMEOUT(
            anyLabelMatches(panel, QRegularExpression("finger 1: [0-9]+,[0-9]{2} N")), 1000);
        QLocale::setDefault(QLocale::c());
        // The grasp was taken where the fingertips came to rest, and the log says so;
        // and on which thread and priority the link runs.
        QTRY_VERIFY_WITH_TIMEOUT(logText(panel).contains("grasp taken at the measured fingertips"),
                                 1000);
        QVERIFY2(logText(panel).contains("fingertips settled") &&
                     logText(panel).contains("on its own thread"),
                 qPrintable(logText(panel)));
        QTest::keyClick(&panel, Qt::Key_Escape);
        QTRY_COMPARE_WITH_TIMEOUT(panel.state(), SessionState::Stopped, 500);
        QTRY_VERIFY_WITH_TIMEOUT(anyLabelContains(panel, "relaxed"), 1000);
        QTest::mouseClick(button(panel, "Disconnect"), Qt::LeftButton);
        QVERIFY(!panel.connected());
        QVERIFY(waitClosed(panel));
        QCOMPARE(sim.stop().value("estops"), 1);
    }

    void thePortIsReleasedOnDisconnect() {
        SimProcess sim;
        const QString pty = sim.start({"--pty"});
        widgets::HandPanel panel;
        panel.setTeleopLoop(boxLoop());
        panel.connectTo(pty, 115200, false);
        QTRY_COMPARE_WITH_TIMEOUT(panel.state(), SessionState::Holding, 2000);
        hw::SerialLink other;
        QString error;
        QVERIFY2(!other.open(pty, 115200, error), "the connected port was not locked");
        QTest::mouseClick(button(panel, "Disconnect"), Qt::LeftButton);
        QVERIFY(waitClosed(panel));
        QVERIFY2(other.open(pty, 115200, error), qPrintable(error));
        other.close();
        sim.stop();
    }

    void aNewDeviceGetsNoForceUntilStream() {
        QTemporaryDir dir;
        const QString link = dir.filePath("hand");
        widgets::HandPanel panel;
        const auto first = streamOnce(panel, link, 300);
        if (QTest::currentTestFailed()) return;
        QVERIFY(first.value("forces") > 0);
        // Another simulator at the same path: it may be another hand, or this
        // one after a power cycle with the object gone.
        SimProcess second;
        QCOMPARE(second.start({"--pty", "--link", link}), link);
        QTRY_VERIFY_WITH_TIMEOUT(panel.state() == SessionState::Holding &&
                                     panel.snapshot().telemetryCount > 0 &&
                                     panel.snapshot().heldAfterLoss,
                                 5000);
        QTest::qWait(1000);  // heartbeats only, whatever time passes
        QCOMPARE(panel.state(), SessionState::Holding);
        QVERIFY2(logText(panel).contains("holding without forces until asked to stream again"),
                 qPrintable(logText(panel)));
        QVERIFY(anyLabelContains(panel, "no force until Stream is pressed again"));
        QVERIFY(panel.alarm().contains("no force until Stream is pressed again"));
        QVERIFY(button(panel, "Stream")->isEnabled());
        QTest::mouseClick(button(panel, "Stream"), Qt::LeftButton);
        QTRY_COMPARE_WITH_TIMEOUT(panel.state(), SessionState::Streaming, 3000);
        QVERIFY(!panel.snapshot().heldAfterLoss);
        QTRY_VERIFY_WITH_TIMEOUT(panel.alarm().isEmpty(), 1000);
        QTest::qWait(300);
        const qint64 heldHellos = panel.snapshot().counters.hellosSent;
        QTest::mouseClick(button(panel, "Disconnect"), Qt::LeftButton);
        QVERIFY(waitClosed(panel));
        const auto c = second.stop();
        QVERIFY(heldHellos >= 1);
        // Forces only after Stream: the hand got COMMANDs with forces, all of them after it.
        QVERIFY(c.value("forces") > 0);
        QCOMPARE(c.value("watchdog"), 0);
    }

    void aRestartedDeviceWhileHeldGetsNoCommandAtAll() {
        QTemporaryDir dir;
        const QString link = dir.filePath("hand");
        widgets::HandPanel panel;
        streamOnce(panel, link, 0);
        if (QTest::currentTestFailed()) return;
        SimProcess second;
        QCOMPARE(second.start({"--pty", "--link", link}), link);
        QTRY_VERIFY_WITH_TIMEOUT(
            panel.state() == SessionState::Holding && panel.snapshot().telemetryCount > 0, 5000);
        QTest::qWait(1000);
        const auto c = second.stop();
        QVERIFY(c.value("hellos") >= 1);   // it was talked to
        QCOMPARE(c.value("commands"), 0);  // but never commanded
        QCOMPARE(c.value("forces"), 0);
    }

    void staleValuesAreGreyedWithTheirAge() {
        SimProcess sim;
        const QString pty = sim.start({"--pty"});
        widgets::HandPanel panel;
        QSignalSpy alarms(&panel, &widgets::HandPanel::alarmChanged);
        panel.setTeleopLoop(boxLoop());
        panel.connectTo(pty, 115200, true);
        QTRY_COMPARE_WITH_TIMEOUT(panel.state(), SessionState::Streaming, 3000);
        QTRY_VERIFY_WITH_TIMEOUT(labelStartingWith(panel, "Measured forces"), 1000);
        QLabel* forces = labelStartingWith(panel, "Measured forces");
        QLabel* hand = labelStartingWith(panel, "Hand: trigrasp-handsim");
        QVERIFY(hand);
        QVERIFY2(QRegularExpression(R"(\(\d+ ms ago\)$)").match(forces->text()).hasMatch(),
                 qPrintable(forces->text()));
        QVERIFY(forces->isEnabled() && !forces->property("stale").toBool());
        QVERIFY(panel.alarm().isEmpty());
        sim.stop();
        // Past 250 ms without TELEMETRY: grey, and how old.
        QTRY_VERIFY_WITH_TIMEOUT(forces->property("stale").toBool(), 1000);
        QVERIFY(!forces->isEnabled());
        QVERIFY(!hand->isEnabled() && hand->property("stale").toBool());
        QVERIFY2(QRegularExpression(R"(— \d+ ms old: no TELEMETRY since$)")
                     .match(forces->text())
                     .hasMatch(),
                 qPrintable(forces->text()));
        QTRY_VERIFY_WITH_TIMEOUT(forces->text().contains(QRegularExpression(R"(— 1\.\d s old)")),
                                 2000);
        QVERIFY2(hand->text().contains("status: armed"),
                 qPrintable(hand->text()));  // the last status, aged
        QTRY_VERIFY_WITH_TIMEOUT(panel.alarm().startsWith("Hand link lost"), 1000);
        QVERIFY(!alarms.isEmpty());
        QCOMPARE(alarms.last().first().toString(), panel.alarm());
    }
};

QTEST_MAIN(TestHandPanel)
#include "tst_hw_hand_panel.moc"
