// Teleoperation against the simulator: the GraspTracker's forces reach the
// hand while it moves; a hand too weak for the solution gets none of them;
// trigrasp-cli teleop logs every frame and sends ESTOP on SIGINT, SIGTERM, SIGHUP.
#include "BoxGrasp.h"
#include "SessionProbe.h"
#include "SimProcess.h"

#include "hw/codec/ForceLimit.h"
#include "hw/link/Session.h"
#include "hw/teleop/CsvLog.h"
#include "hw/teleop/TeleopLoop.h"

#include <QElapsedTimer>
#include <QFile>
#include <QTemporaryDir>
#include <QTest>
#include <cmath>
#include <csignal>
#include <cstdlib>
#include <fcntl.h>
#include <unistd.h>

using namespace trigrasp::hw;

namespace {

SessionConfig configFor(const QString& port) {
    SessionConfig c;
    c.port = port;
    return c;
}

QString cli() { return QStringLiteral(TRIGRASP_BINARY_DIR "/bin/trigrasp-cli"); }
QString boxScene() { return QStringLiteral(TRIGRASP_SOURCE_DIR "/assets/scenes/box.trigrasp.json"); }

}  // namespace

class TestTeleop : public QObject {
    Q_OBJECT
private slots:
    void followsTheMovingHand() {
        SimProcess sim;
        const QString pty = sim.start({"--pty", "--motion", "turn", "--motion-period", "1"});
        TeleopLoop loop(boxGraspSpec(), boxLoad());
        Session session(loop);
        int withForces = 0;
        double firstF1x = 0, maxChange = 0;
        connect(&session, &Session::commandSent, [&](const Command& c, qint64) {
            if (!(c.flags & kFlagFeasible)) return;
            if (withForces++ == 0) firstF1x = c.forcesN[0];
            maxChange = std::max(maxChange, std::abs(double(c.forcesN[0]) - firstF1x));
        });
        QVERIFY(session.start(configFor(pty)));
        QTRY_COMPARE_WITH_TIMEOUT(session.state(), SessionState::Streaming, 3000);
        QTest::qWait(800);
        QVERIFY2(withForces > 40, qPrintable(QString::number(withForces)));
        QVERIFY(maxChange > 1e-3);  // forces follow the turning object
        QVERIFY(loop.solution().displacement.angleRad > 0.0);
        session.close();
        const auto c = sim.stop();
        QCOMPARE(c.value("refused"), 0);
        QCOMPARE(c.value("lost"), 0);
    }

    void weakHandGetsNoForce() {
        SimProcess sim;
        const QString pty = sim.start({"--pty", "--max-force", "0.05"});
        TeleopLoop loop(boxGraspSpec(), boxLoad());
        Session session(loop);
        SessionProbe probe(session);
        int withForces = 0;
        connect(&session, &Session::commandSent, [&](const Command& c, qint64) {
            withForces += (c.flags & kFlagFeasible) ? 1 : 0;
            QVERIFY(firstFingerOverLimit(c.forcesN, {0.05f, 0.05f, 0.05f}) < 0);
        });
        QVERIFY(session.start(configFor(pty)));
        QTRY_COMPARE_WITH_TIMEOUT(session.state(), SessionState::Streaming, 3000);
        QTest::qWait(400);
        QCOMPARE(withForces, 0);
        QCOMPARE(session.withheld().reason, Withheld::OverLimit);
        QVERIFY(probe.said("above its limit"));
        session.close();
        const auto c = sim.stop();
        QCOMPARE(c.value("refused"), 0);
        QCOMPARE(c.value("watchdog"), 0);
    }

    void nonFiniteTipsRefusedAtTheDoor() {
        SimProcess sim;
        // From 0.6 s after HELLO the hand reports finger 1's x as NaN.
        const QString pty = sim.start({"--pty", "--nan-tip-at", "0.6"});
        TeleopLoop loop(boxGraspSpec(), boxLoad());
        Session session(loop);
        SessionProbe probe(session);
        bool refused = false;
        int forcesAfter = 0;
        connect(&session, &Session::notice, [&](NoticeLevel, const QString& text) {
            refused = refused || text.startsWith("TELEMETRY finger 1 x is NaN");
        });
        connect(&session, &Session::commandSent, [&](const Command& c, qint64) {
            if (refused && (c.flags & kFlagFeasible)) ++forcesAfter;
        });
        int nonFiniteSeen = 0;
        connect(&session, &Session::telemetryReceived, [&](const Telemetry& t, qint64) {
            for (float x : t.tipsM) nonFiniteSeen += std::isfinite(x) ? 0 : 1;
        });
        QVERIFY(session.start(configFor(pty)));
        QTRY_COMPARE_WITH_TIMEOUT(session.state(), SessionState::Streaming, 3000);
        QTest::qWait(1200);  // NaN from 0.6 s after HELLO: at least 0.5 s of it
        QVERIFY2(!probe.said("friction cone") && !probe.said("finger 0"), qPrintable(probe.notices.join('\n')));
        QVERIFY(probe.said("TELEMETRY finger 1 x is NaN: expected finite fingertip positions (m)"));
        QVERIFY(session.stats().telemetryRefused > 50);  // 200 Hz for 0.5 s or more, each counted
        QCOMPARE(nonFiniteSeen, 0);                      // none passed on
        QCOMPARE(forcesAfter, 0);                        // no forces from stale tips
        QVERIFY(std::isfinite(session.lastTelemetry().tipsM[0]));
        QVERIFY(loop.solution().feasible);  // the tracker never saw the NaN
        session.close();
        sim.stop();
    }

    void cliLogsAndStopsOnSignal_data() {
        QTest::addColumn<int>("signal");
        QTest::newRow("SIGINT") << SIGINT;
        QTest::newRow("SIGTERM") << SIGTERM;
        QTest::newRow("SIGHUP") << SIGHUP;
    }

    void cliLogsAndStopsOnSignal() {
        QFETCH(int, signal);
        QTemporaryDir dir;
        const QString csv = dir.filePath("run.csv");
        SimProcess sim;
        const QString pty = sim.start({"--pty"});
        QProcess p;
        p.start(cli(), {"teleop", "--port", pty, "--scene", boxScene(), "--log", csv, "--rate", "200"});
        QVERIFY(p.waitForStarted());
        QByteArray err;
        QTRY_VERIFY_WITH_TIMEOUT((err += p.readAllStandardError()).contains("commanding forces"), 4000);
        QTest::qWait(1000);
        ::kill(pid_t(p.processId()), signal);
        QVERIFY(p.waitForFinished(3000));
        QCOMPARE(p.exitStatus(), QProcess::NormalExit);  // handled, not killed by it
        QCOMPARE(p.exitCode(), 128 + signal);
        QVERIFY(p.readAllStandardOutput().contains("telemetry-to-command median"));
        QFile f(csv);
        QVERIFY(f.open(QIODevice::ReadOnly));
        const QList<QByteArray> lines = f.readAll().split('\n');
        QCOMPARE(lines.first() + '\n', QByteArray(CsvLog::header()));
        QVERIFY(lines.last().isEmpty());  // the last line is complete
        int commands = 0, telemetry = 0;
        for (const QByteArray& l : lines) {
            commands += l.contains(",COMMAND,") ? 1 : 0;
            telemetry += l.contains(",TELEMETRY,") ? 1 : 0;
        }
        QVERIFY2(commands > 100 && telemetry > 150, qPrintable(QString("%1 %2").arg(commands).arg(telemetry)));
        const auto c = sim.stop();
        QCOMPARE(c.value("estops"), 1);
        QCOMPARE(c.value("commands"), commands);  // every command sent is in the log
    }

    void cliExitsOnAnIncompatibleHand() {
        SimProcess sim;
        const QString pty = sim.start({"--pty", "--fingers", "4"});
        QProcess p;
        p.start(cli(), {"teleop", "--port", pty, "--scene", boxScene()});
        QVERIFY(p.waitForFinished(3000));  // at once, not after a timeout or SIGINT
        QCOMPARE(p.exitCode(), 1);
        QVERIFY(p.readAllStandardError().contains("the hand reports 4 fingers, expected 3"));
        QCOMPARE(sim.stop().value("commands"), 0);
    }

    void cliExitsWhenTheApproachFails() {
        SimProcess sim;
        // Finger 1 stops 5 mm short of its target: the 2 mm approach never succeeds.
        const QString pty = sim.start({"--pty", "--tip-offset-mm", "5"});
        QProcess p;
        QElapsedTimer t;
        t.start();
        p.start(cli(), {"teleop", "--port", pty, "--scene", boxScene(), "--approach-timeout", "1"});
        QVERIFY(p.waitForFinished(4000));
        QVERIFY2(t.elapsed() < 3000, qPrintable(QString::number(t.elapsed())));
        QCOMPARE(p.exitCode(), 1);
        const QByteArray err = p.readAllStandardError();
        QVERIFY2(err.contains("approach failed: after 1 s finger 1 is still 5.0 mm"), err.constData());
        const auto c = sim.stop();
        QCOMPARE(c.value("estops"), 1);  // the approach commanded the fingers: released on exit
    }

    void cliFailsWhenNoForceWasSent() {
        SimProcess sim;
        // Finger 1 settles 1.5 mm off its target: within the 2 mm approach
        // tolerance, outside the tracker's slip tolerance (1 % of the longest
        // edge, about 0.5 mm here), so every solution is withheld.
        const QString pty = sim.start({"--pty", "--tip-offset-mm", "1.5"});
        QProcess p;
        p.start(cli(), {"teleop", "--port", pty, "--scene", boxScene(), "--duration", "1.5"});
        QVERIFY(p.waitForFinished(5000));
        const QByteArray err = p.readAllStandardError();
        QVERIFY2(err.contains("approach done"), err.constData());
        QVERIFY2(!err.contains("commanding forces"), err.constData());  // none went out
        QVERIFY2(err.contains("no COMMAND with forces was sent in this run: the fingertips slip"), err.constData());
        QCOMPARE(p.exitCode(), 1);
        sim.stop();
    }

    void cliSaysNoHandAnswered() {
        const int master = posix_openpt(O_RDWR | O_NOCTTY);
        QVERIFY(master >= 0 && grantpt(master) == 0 && unlockpt(master) == 0);
        QProcess p;
        p.start(cli(), {"teleop", "--port", QString::fromLocal8Bit(ptsname(master)), "--scene", boxScene()});
        QVERIFY(p.waitForFinished(5000));
        QCOMPARE(p.exitCode(), 1);
        const QByteArray err = p.readAllStandardError();
        QVERIFY(err.contains("no hand answered"));
        QVERIFY2(!err.contains("still trying"), err.constData());  // it does not: it exits
        ::close(master);
    }

    void cliRefusesBadInput_data() {
        QTest::addColumn<QStringList>("args");
        QTest::addColumn<QString>("message");
        // 3e6 s is 3e9 ms, more than the run's int millisecond timer holds.
        QTest::newRow("duration") << QStringList{"--duration", "3000000"}
                                  << "--duration: expected a number in [0, 2e+06], got '3000000'";
        QTest::newRow("mode") << QStringList{"--mode", "fast"} << "--mode: expected follow or drive, got 'fast'";
    }

    void cliRefusesBadInput() {
        QFETCH(QStringList, args);
        QFETCH(QString, message);
        const int master = posix_openpt(O_RDWR | O_NOCTTY);
        QVERIFY(master >= 0 && grantpt(master) == 0 && unlockpt(master) == 0);
        QProcess p;
        p.start(cli(), QStringList{"teleop", "--port", QString::fromLocal8Bit(ptsname(master)), "--scene", boxScene()} +
                           args);
        QVERIFY(p.waitForFinished(5000));
        const QByteArray err = p.readAllStandardError();
        QCOMPARE(p.exitCode(), 2);
        QVERIFY2(err.contains(message.toUtf8()), err.constData());
        ::close(master);
    }
};

QTEST_GUILESS_MAIN(TestTeleop)
#include "test_teleop.moc"
