// Teleoperation against the simulator: the GraspTracker's forces reach the
// hand while it moves; a hand too weak for the solution gets none of them;
// trigrasp-cli teleop logs every frame and sends ESTOP on SIGINT, SIGTERM, SIGHUP.
#include <fcntl.h>
#include <unistd.h>

#include <QElapsedTimer>
#include <QFile>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <QTest>
#include <QTimer>
#include <cmath>
#include <csignal>
#include <cstdlib>

#include "BoxGrasp.h"
#include "SessionProbe.h"
#include "SimProcess.h"
#include "SimSession.h"
#include "hw/codec/ForceLimit.h"
#include "hw/link/Session.h"
#include "hw/teleop/CsvLog.h"
#include "hw/teleop/TeleopLoop.h"

using namespace trigrasp::hw;

namespace {

QString cli() { return QStringLiteral(TRIGRASP_BINARY_DIR "/bin/trigrasp-cli"); }
QString boxScene() {
    return QStringLiteral(TRIGRASP_SOURCE_DIR "/assets/scenes/box.trigrasp.json");
}

}  // namespace

class TestTeleop : public QObject {
    Q_OBJECT
private slots:
    void followsTheMovingHand() {
        auto&& [sim, pty, loop, session, probe] = SimRig<TeleopLoop>(
            {"--pty", "--motion", "turn", "--motion-period", "1"}, boxGraspSpec(), boxLoad());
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
        auto&& [sim, pty, loop, session, probe] =
            SimRig<TeleopLoop>({"--pty", "--max-force", "0.05"}, boxGraspSpec(), boxLoad());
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
        // From 0.6 s after HELLO the hand reports finger 1's x as NaN.
        auto&& [sim, pty, loop, session, probe] =
            SimRig<TeleopLoop>({"--pty", "--nan-tip-at", "0.6"}, boxGraspSpec(), boxLoad());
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
        QVERIFY2(!probe.said("friction cone") && !probe.said("finger 0"),
                 qPrintable(probe.notices.join('\n')));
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
        p.start(cli(),
                {"teleop", "--port", pty, "--scene", boxScene(), "--log", csv, "--rate", "200"});
        QVERIFY(p.waitForStarted());
        QByteArray err;
        QTRY_VERIFY_WITH_TIMEOUT((err += p.readAllStandardError()).contains("commanding forces"),
                                 4000);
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
        QVERIFY2(commands > 100 && telemetry > 150,
                 qPrintable(QString("%1 %2").arg(commands).arg(telemetry)));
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
        QVERIFY2(err.contains("approach failed: after 1 s finger 1 is still 5.0 mm"),
                 err.constData());
        const auto c = sim.stop();
        QCOMPARE(c.value("estops"), 1);  // the approach commanded the fingers: released on exit
    }

    void cliCommandsAFingerStoppedShort() {
        SimProcess sim;
        // Finger 1 is blocked by the object 1.5 mm short of its target: within
        // the 2 mm approach tolerance, outside the tracker's slip tolerance (1 %
        // of the longest edge, 0.51 mm here) when measured against the plan.
        const QString pty = sim.start({"--pty", "--tip-offset-mm", "1.5"});
        QProcess p;
        p.start(cli(), {"teleop", "--port", pty, "--scene", boxScene(), "--duration", "1.5"});
        QVERIFY(p.waitForFinished(5000));
        const QByteArray err = p.readAllStandardError();
        QVERIFY2(err.contains("approach done"), err.constData());
        QVERIFY2(err.contains("fingertips settled"), err.constData());
        QVERIFY2(err.contains("grasp taken at the measured fingertips (largest offset from the "
                              "plan: finger 1, 1.5 mm)"),
                 err.constData());
        QVERIFY2(err.contains("commanding forces"), err.constData());
        QVERIFY2(!err.contains("slip") && !err.contains("not sending forces"), err.constData());
        QCOMPARE(p.exitCode(), 0);
        const auto c = sim.stop();
        // 100 Hz for 1.5 s less connecting and the approach (31 mm at 0.25 m/s,
        // 0.13 s): about 135 reach the hand; 100 leaves room for a busy machine.
        QVERIFY2(c.value("forces") > 100, qPrintable(sim.stderrText()));
        QCOMPARE(c.value("refused"), 0);
    }

    void unblockedHandTakesTheGraspWhereItStopped() {
        // TELEMETRY at 500 Hz: a finger on its way moves 0.5 mm per frame at
        // 0.25 m/s, so the approach ends (the last finger within 2 mm) 1.5 to
        // 2 mm short and the fingers need four more frames to arrive.
        auto&& [sim, pty, loop, session, probe] =
            SimRig<TeleopLoop>({"--pty", "--telemetry-hz", "500"}, boxGraspSpec(), boxLoad());
        Telemetry atStreaming;
        bool streaming = false;
        connect(&session, &Session::stateChanged, [&](SessionState s) {
            if (s != SessionState::Streaming || streaming) return;
            streaming = true;
            atStreaming = session.lastTelemetry();  // the frame that ended the wait for forces
        });
        int withForces = 0;
        connect(&session, &Session::commandSent,
                [&](const Command& c, qint64) { withForces += (c.flags & kFlagFeasible) ? 1 : 0; });
        SessionConfig config = configFor(pty);
        config.baud = 1000000;  // carries 500 TELEMETRY a second (a pty does not care)
        QVERIFY(session.start(config));
        QTRY_VERIFY_WITH_TIMEOUT(streaming, 3000);
        QTest::qWait(500);
        QVERIFY2(probe.said("fingertips settled"), qPrintable(probe.notices.join('\n')));
        // The grasp is taken at the measured fingertips of that frame (float to
        // double is exact) ...
        const trigrasp::grasp::Triple measured = toTriple(atStreaming.tipsM);
        const auto spec = boxGraspSpec();
        for (int j = 0; j < 3; ++j) {
            QVERIFY((loop.tracker().tipsInitial()[j] - measured[j]).norm() == 0.0);
            // ... where the unblocked fingers had come to rest on their targets:
            // the simulator ends on the binary32 target, within half a float
            // spacing (1.9e-9 m at 50 mm) of the plan. Taken in the frame that
            // ended the approach, or any of the next three, the last finger to
            // arrive would be 0.5 to 2 mm off.
            const double off = (measured[j] - spec.contacts[j].position).norm();
            QVERIFY2(off <= 1e-8, qPrintable(QString("finger %1: %2 m").arg(j + 1).arg(off)));
        }
        QVERIFY2(withForces > 40, qPrintable(QString::number(withForces)));  // 100 Hz for 0.5 s
        QVERIFY(loop.solution().feasible);
        QVERIFY(!probe.said("slip"));
        session.close();
        const auto c = sim.stop();
        QCOMPARE(c.value("forces"), withForces);  // each reached the hand
    }

    void everyApproachAimsAtThePlan() {
        SimProcess sim;
        // Finger 1 blocked 1.5 mm short of its target; the hand goes silent for
        // 400 ms, 0.6 s after the first HELLO: the host reconnects and approaches again.
        const QString pty = sim.start(
            {"--pty", "--tip-offset-mm", "1.5", "--stall-at", "0.6", "--stall-ms", "400"});
        const auto spec = boxGraspSpec();
        TeleopLoop loop(spec, boxLoad());
        // Driven 5 mm up: the fingers are away from the plan when the link is
        // lost, so the new approach has to bring them back.
        loop.setMode(TeleopMode::Drive);
        const Eigen::Isometry3d lift(Eigen::Translation3d(0, 0, 0.005));
        loop.setDrivenDisplacement(lift);
        const Floats9 planned = toFloats(trigrasp::grasp::Triple{
            spec.contacts[0].position, spec.contacts[1].position, spec.contacts[2].position});
        Session session(loop);
        SessionProbe probe(session);
        bool reconnected = false;
        int forcesBefore = 0, forcesAfter = 0, approachCommands = 0, offPlan = 0;
        Floats9 drivenAfter{};
        connect(&session, &Session::stateChanged, [&](SessionState s) {
            reconnected = reconnected || s == SessionState::Reconnecting;
            // Held after the loss: streamed again as the user would, by asking.
            if (reconnected && s == SessionState::Holding)
                QTimer::singleShot(0, &session, [&] { session.stream(); });
        });
        connect(&session, &Session::commandSent, [&](const Command& c, qint64) {
            if (c.flags & kFlagFeasible) {
                ++(reconnected ? forcesAfter : forcesBefore);
                if (reconnected) drivenAfter = c.tipsM;
            } else if (reconnected) {
                ++approachCommands;  // the new approach and settle: the plan, neither the taken nor
                                     // the driven tips
                offPlan += c.tipsM == planned ? 0 : 1;
            }
        });
        QVERIFY(session.start(configFor(pty)));
        QTRY_VERIFY_WITH_TIMEOUT(forcesBefore > 0, 3000);
        QTRY_VERIFY_WITH_TIMEOUT(reconnected, 3000);
        QTRY_VERIFY2_WITH_TIMEOUT(forcesAfter > 20, qPrintable(probe.notices.join('\n')), 4000);
        QVERIFY(approachCommands > 0);
        QCOMPARE(offPlan, 0);
        QCOMPARE(loop.approachTargets(), planned);
        // Taken again after that approach, at the plan's height (not the driven
        // one), finger 1 1.5 mm off the plan along x; driven from there.
        const auto& taken = loop.tracker().tipsInitial();
        QVERIFY(std::abs(taken[0].x() - (spec.contacts[0].position.x() + 0.0015)) < 1e-6);
        for (int j = 0; j < 3; ++j)
            QVERIFY(std::abs(taken[j].z() - spec.contacts[j].position.z()) < 1e-6);
        trigrasp::grasp::Triple moved = taken;
        for (auto& p : moved) p = lift * p;
        QCOMPARE(drivenAfter, toFloats(moved));
        QVERIFY2(probe.notices.filter("fingertips settled").size() == 2,
                 qPrintable(probe.notices.join('\n')));
        QVERIFY(!probe.said("slip"));
        session.close();
        sim.stop();
    }

    void cliExitsWhenTheFingertipsDoNotSettle() {
        SimProcess sim;
        // Finger 1's reading jumps 0.2 mm between frames: four times the settle
        // tolerance (0.05 mm), under the slip tolerance (0.51 mm).
        const QString pty = sim.start({"--pty", "--tip-jitter-mm", "0.2"});
        QProcess p;
        QElapsedTimer t;
        t.start();
        p.start(cli(), {"teleop", "--port", pty, "--scene", boxScene(), "--approach-timeout", "1",
                        "--duration", "3"});
        QVERIFY(p.waitForFinished(5000));
        QVERIFY2(t.elapsed() < 2500,
                 qPrintable(QString::number(t.elapsed())));  // the timeout, not --duration
        QCOMPARE(p.exitCode(), 1);
        const QByteArray err = p.readAllStandardError();
        QVERIFY2(err.contains("approach done"), err.constData());
        QVERIFY2(
            err.contains(
                "approach failed: after 1 s the fingertips have not settled: finger 1 still moved "
                "0.20 mm between two TELEMETRY frames (settle tolerance 0.05 mm)"),
            err.constData());
        const auto c = sim.stop();
        QCOMPARE(c.value("forces"), 0);
        QCOMPARE(c.value("estops"), 1);  // the targets were commanded: released on exit
    }

    void cliSettlesWithinTheTolerance() {
        SimProcess sim;
        // A jump of 0.03 mm between frames is below the 0.05 mm settle tolerance.
        // Drive mode keeps the targets still (following the reading would feed its noise back).
        const QString pty = sim.start({"--pty", "--tip-jitter-mm", "0.03"});
        QProcess p;
        p.start(cli(), {"teleop", "--port", pty, "--scene", boxScene(), "--mode", "drive",
                        "--duration", "1"});
        QVERIFY(p.waitForFinished(5000));
        const QByteArray err = p.readAllStandardError();
        QVERIFY2(err.contains("fingertips settled"), err.constData());
        QVERIFY2(err.contains("commanding forces"), err.constData());
        QVERIFY2(!err.contains("slip") && !err.contains("not sending forces"), err.constData());
        QCOMPARE(p.exitCode(), 0);
        const auto c = sim.stop();
        QVERIFY2(c.value("forces") > 50,
                 qPrintable(sim.stderrText()));  // about 85 in 1 s less the approach
    }

    void cliSettleToleranceIsAnOption() {
        SimProcess sim;
        // The reading that never settles at 0.05 mm (0.2 mm between frames)
        // settles with a tolerance of 0.3 mm, and forces go out; in follow
        // mode (the default) too, whose targets fed the noise back and
        // withheld about half the COMMANDs as slip.
        const QString pty = sim.start({"--pty", "--tip-jitter-mm", "0.2"});
        QProcess p;
        p.start(cli(), {"teleop", "--port", pty, "--scene", boxScene(), "--duration", "1.5",
                        "--settle-tolerance", "0.3"});
        QVERIFY(p.waitForFinished(5000));
        const QByteArray err = p.readAllStandardError();
        QVERIFY2(err.contains("fingertips settled") && err.contains("commanding forces"),
                 err.constData());
        QVERIFY2(!err.contains("slip"), err.constData());
        QCOMPARE(p.exitCode(), 0);
        const auto c = sim.stop();
        QVERIFY2(c.value("forces") > 50, qPrintable(sim.stderrText()));
    }

    void cliFailsWhenNoForceWasSent() {
        SimProcess sim;
        // Fingers that carry 0.05 N: below what the box's grasp needs, so every
        // solution is withheld as over the hand's limit.
        const QString pty = sim.start({"--pty", "--max-force", "0.05"});
        QProcess p;
        p.start(cli(), {"teleop", "--port", pty, "--scene", boxScene(), "--duration", "1"});
        QVERIFY(p.waitForFinished(5000));
        const QByteArray err = p.readAllStandardError();
        QVERIFY2(err.contains("approach done"), err.constData());
        QVERIFY2(err.contains("fingertips settled"), err.constData());
        QVERIFY2(!err.contains("commanding forces"), err.constData());  // none went out
        const QRegularExpression why(
            "no COMMAND with forces was sent in this run: finger [123] would need "
            "[0-9.]+ N, above its limit of 0\\.050 N");
        QVERIFY2(why.match(QString::fromUtf8(err)).hasMatch(), err.constData());
        QCOMPARE(p.exitCode(), 1);
        const auto c = sim.stop();
        QCOMPARE(c.value("forces"), 0);
        QVERIFY(c.value("commands") > 0);  // the approach's, without forces
    }

    void cliSaysNoHandAnswered() {
        const int master = posix_openpt(O_RDWR | O_NOCTTY);
        QVERIFY(master >= 0 && grantpt(master) == 0 && unlockpt(master) == 0);
        QProcess p;
        p.start(cli(), {"teleop", "--port", QString::fromLocal8Bit(ptsname(master)), "--scene",
                        boxScene()});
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
                                  << "--duration: expected a number in [0, 2000000], got '3000000'";
        QTest::newRow("mode") << QStringList{"--mode", "fast"}
                              << "--mode: expected follow or drive, got 'fast'";
        QTest::newRow("settle") << QStringList{"--settle-tolerance", "3"}
                                << "--settle-tolerance: expected a number in [0.001, 2], got '3'";
    }

    void cliRefusesBadInput() {
        QFETCH(QStringList, args);
        QFETCH(QString, message);
        const int master = posix_openpt(O_RDWR | O_NOCTTY);
        QVERIFY(master >= 0 && grantpt(master) == 0 && unlockpt(master) == 0);
        QProcess p;
        p.start(cli(), QStringList{"teleop", "--port", QString::fromLocal8Bit(ptsname(master)),
                                   "--scene", boxScene()} +
                           args);
        QVERIFY(p.waitForFinished(5000));
        const QByteArray err = p.readAllStandardError();
        QCOMPARE(p.exitCode(), 2);
        QVERIFY2(err.contains(message.toUtf8()), err.constData());
        ::close(master);
    }
};

QTEST_GUILESS_MAIN(TestTeleop)
#include "tst_hw_teleop.moc"
