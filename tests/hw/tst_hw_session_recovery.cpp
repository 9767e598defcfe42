// The host session against trigrasp-handsim when the hand goes away: the
// host watchdog, ESTOP and reconnecting, holding after a loss, reopening
// the port, and which path a port name opens.
#include <QDir>
#include <QTemporaryDir>
#include <QTest>

#include "FixedSource.h"
#include "SessionHelpers.h"
#include "SessionProbe.h"
#include "SimProcess.h"
#include "SimSession.h"
#include "hw/codec/ForceLimit.h"
#include "hw/link/Session.h"

using namespace trigrasp::hw;

class TestSessionRecovery : public QObject {
    Q_OBJECT
private slots:
    void hostWatchdogAndReconnect() {
        // The hand goes silent for 600 ms, 0.5 s after the first HELLO.
        auto&& [sim, pty, source, session, probe] =
            SimSession({"--pty", "--stall-at", "0.5", "--stall-ms", "600"});
        QVERIFY(session.start(configFor(pty)));
        QTRY_COMPARE_WITH_TIMEOUT(session.state(), SessionState::Streaming, 3000);
        QTRY_COMPARE_WITH_TIMEOUT(session.state(), SessionState::Reconnecting, 2000);
        const qint64 silentUs = probe.enteredAt(SessionState::Reconnecting) - probe.lastTelemetryUs;
        // 250 ms without TELEMETRY; the service tick is 10 ms, the rest is scheduling slack.
        QVERIFY2(silentUs >= 250'000 && silentUs <= 400'000, qPrintable(QString::number(silentUs)));
        QVERIFY(probe.said("no TELEMETRY"));
        const auto commands = session.stats().commandsSent;
        runFor(100);
        QCOMPARE(session.stats().commandsSent, commands);  // stopped commanding
        // The hand answers again: held, heartbeats only, until asked to stream.
        QTRY_COMPARE_WITH_TIMEOUT(session.state(), SessionState::Holding, 3000);
        QVERIFY(session.heldAfterLoss());
        QVERIFY(probe.said("holding without forces until asked to stream again"));
        runFor(300);
        QCOMPARE(session.state(), SessionState::Holding);
        QCOMPARE(session.stats().commandsSent, commands);
        session.stream();
        QTRY_COMPARE_WITH_TIMEOUT(session.state(), SessionState::Streaming, 3000);
        QVERIFY(!session.heldAfterLoss());
        session.close();
        const auto c = sim.stop();
        QVERIFY(c.value("hellos") >= 2);
        QCOMPARE(c.value("watchdog"), 1);  // the hand's own watchdog tripped during the stall
    }

    void hostWatchdogReleasesTheHand() {
        // 0.5 s after the first HELLO the hand's frames stop reaching the host
        // for 800 ms; the hand still hears the host (its watchdog stays fed).
        auto&& [sim, pty, source, session, probe] =
            SimSession({"--pty", "--mute-at", "0.5", "--mute-ms", "800"});
        QVERIFY(session.start(configFor(pty)));
        QTRY_COMPARE_WITH_TIMEOUT(session.state(), SessionState::Streaming, 3000);
        QTRY_COMPARE_WITH_TIMEOUT(session.state(), SessionState::Reconnecting, 2000);
        QVERIFY(probe.said("sent ESTOP"));
        // The first TELEMETRY that comes through again: the hand applies no force.
        Telemetry first;
        bool got = false;
        connect(&session, &Session::telemetryReceived, [&](const Telemetry& t, qint64) {
            if (!got) first = t;
            got = true;
        });
        QTRY_VERIFY_WITH_TIMEOUT(got, 2000);
        for (int i = 0; i < 9; ++i)
            QVERIFY2(first.forcesN[i] == 0.0f, qPrintable(QString::number(first.forcesN[i])));
        QTRY_COMPARE_WITH_TIMEOUT(session.state(), SessionState::Holding, 3000);
        session.stream();
        QTRY_COMPARE_WITH_TIMEOUT(session.state(), SessionState::Streaming, 3000);
        session.emergencyStop();
        session.close();
        const auto c = sim.stop();
        QCOMPARE(c.value("estops"), 2);    // the host watchdog's, then the user's
        QCOMPARE(c.value("watchdog"), 0);  // the hand was fed throughout
    }

    void closeWhileReconnectingSendsEstop() {
        SimProcess sim;
        const QString pty = sim.start({"--pty", "--mute-at", "0.5", "--mute-ms", "10000"});
        FixedSource source;
        Session session(source);
        QVERIFY(session.start(configFor(pty)));
        QTRY_COMPARE_WITH_TIMEOUT(session.state(), SessionState::Streaming, 3000);
        QTRY_COMPARE_WITH_TIMEOUT(session.state(), SessionState::Reconnecting, 2000);
        runFor(100);
        session.close();  // no ACK came for the watchdog's ESTOP: send another
        const auto c = sim.stop();
        QCOMPARE(c.value("estops"), 2);
    }

    void reconnectAfterDisconnect() {
        QTemporaryDir dir;
        const QString link = dir.filePath("hand");
        SimProcess sim;
        QCOMPARE(sim.start({"--pty", "--link", link, "--disconnect-after", "0.6", "--reappear-ms",
                            "400"}),
                 link);
        FixedSource source;
        Session session(source);
        SessionProbe probe(session);
        QVERIFY(session.start(configFor(link)));
        QTRY_COMPARE_WITH_TIMEOUT(session.state(), SessionState::Streaming, 3000);
        QTRY_VERIFY_WITH_TIMEOUT(probe.enteredAt(SessionState::WaitingForDevice) > 0 ||
                                     probe.enteredAt(SessionState::Reconnecting) > 0,
                                 2000);
        const qint64 lostAt = trigrasp::hw::monotonicUs();
        // The device back at the same path: it may be another hand; held until asked to stream.
        QTRY_VERIFY_WITH_TIMEOUT(probe.enteredAt(SessionState::Holding, lostAt) > 0, 4000);
        QCOMPARE(probe.enteredAt(SessionState::Approaching, lostAt), qint64(-1));
        QVERIFY(session.heldAfterLoss());
        session.stream();
        QTRY_VERIFY_WITH_TIMEOUT(probe.enteredAt(SessionState::Streaming, lostAt) > 0, 4000);
        QVERIFY(session.stats().reconnects >= 1);
        session.close();
        sim.stop();
    }

    void relativePortIsOpenedInTheWorkingDirectory() {
        QTemporaryDir dir;
        SimProcess sim;
        QCOMPARE(sim.start({"--pty", "--link", dir.filePath("hand")}), dir.filePath("hand"));
        const QString before = QDir::currentPath();
        QVERIFY(QDir::setCurrent(dir.path()));
        FixedSource source;
        Session session(source);
        SessionProbe probe(session);
        const bool started = session.start(configFor("hand"));  // ./hand, not /dev/hand
        QDir::setCurrent(before);
        QVERIFY2(started, qPrintable(probe.notices.join('\n')));
        QTRY_COMPARE_WITH_TIMEOUT(session.state(), SessionState::Streaming, 3000);
        session.close();
        sim.stop();
        // Nothing by that name here: the error says what was tried.
        QVERIFY(!session.start(configFor("no-such-hand")));
        QVERIFY2(probe.said("cannot open no-such-hand (as /dev/no-such-hand): "),
                 qPrintable(probe.notices.join('\n')));
    }
};

QTEST_GUILESS_MAIN(TestSessionRecovery)
#include "tst_hw_session_recovery.moc"
