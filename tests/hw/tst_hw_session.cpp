// The host session against trigrasp-handsim over a pseudo-terminal:
// handshake, approach, settling, streaming, rate cap, no hand, ESTOP,
// an incompatible hand. Losing the hand: tst_hw_session_recovery; the line
// and what goes on it: tst_hw_session_line.
#include <fcntl.h>

#include <QSignalSpy>
#include <QTest>
#include <cmath>
#include <cstdlib>
#include <limits>

#include "FixedSource.h"
#include "SessionHelpers.h"
#include "SessionProbe.h"
#include "SimProcess.h"
#include "SimSession.h"
#include "hw/codec/ForceLimit.h"
#include "hw/link/Session.h"

using namespace trigrasp::hw;

class TestSession : public QObject {
    Q_OBJECT
private slots:
    void handshakeApproachAndStream() {
        SimProcess sim;
        const QString pty = sim.start({"--pty"});
        QVERIFY(!pty.isEmpty());
        FixedSource source;
        Session session(source);
        SessionProbe probe(session);
        QVERIFY(session.start(configFor(pty)));
        QTRY_COMPARE_WITH_TIMEOUT(session.state(), SessionState::Streaming, 3000);
        QCOMPARE(session.hand().name, QString("trigrasp-handsim"));
        QCOMPARE(session.hand().maxForceN[1], 10.0f);
        // Every fingertip of the last telemetry is within 2 mm of its target.
        const Telemetry& t = session.lastTelemetry();
        for (int i = 0; i < 9; ++i) QVERIFY(std::abs(t.tipsM[i] - source.targets[i]) <= 0.002f);
        const auto before = session.stats().commandsSent;
        runFor(1000);
        const LinkStats& s = session.stats();
        const auto inOneSecond = s.commandsSent - before;
        QVERIFY2(inOneSecond >= 80 && inOneSecond <= 110, qPrintable(QString::number(inOneSecond)));
        QVERIFY(s.telemetryReceived > 150);  // the simulator streams at 200 Hz
        QCOMPARE(s.lost, std::uint64_t(0));
        QCOMPARE(s.badFrames, std::uint64_t(0));
        QVERIFY(s.processingUs.count() > 50);
        QVERIFY(t.forcesN[0] == source.forces[0]);  // the hand applies what was commanded
        session.close();
        const auto c = sim.stop();
        QVERIFY2(c.value("commands") >= 80, qPrintable(sim.stderrText()));
        QCOMPARE(c.value("lost"), 0);
        QCOMPARE(c.value("refused"), 0);
        QCOMPARE(c.value("bad_frames"), 0);
        QCOMPARE(c.value("estops"), 1);  // closing while commanding sends ESTOP
        QCOMPARE(c.value("watchdog"), 0);
    }

    void heartbeatsKeepEveryGapUnder50ms() {
        auto&& [sim, pty, source, session, probe] = SimSession({"--pty"});
        // Heartbeats only: the case with no COMMAND to fill the gaps.
        QVERIFY(session.start(holdingConfigFor(pty)));
        QTRY_COMPARE_WITH_TIMEOUT(session.state(), SessionState::Holding, 2000);
        runFor(2000);
        const auto heartbeats = session.stats().heartbeatsSent;
        session.close();
        const auto c = sim.stop();
        QVERIFY2(heartbeats >= 40, qPrintable(QString::number(heartbeats)));
        // Measured at the hand in real time (a generous check, not a timing
        // claim). A heartbeat due 20 ms after the last frame, on the 10 ms
        // service tick, leaves gaps of 20-30 ms (due at 30 ms: 30-40 ms, 90 %
        // of them at most 35-36 ms here). Due at 40 ms it left 40-50 ms, the
        // 90th percentile 46-50 ms and up to 8 gaps over 50 ms in 2 s. 2 late
        // frames are allowed for a busy machine.
        QVERIFY2(c.value("p90_gap_ms") <= 44, qPrintable(sim.stderrText()));
        QVERIFY2(c.value("late") <= 2, qPrintable(sim.stderrText()));
    }

    void everyForceCommandGivesItsTelemetryAge() {
        SimProcess sim;
        // TELEMETRY at 50 Hz, COMMAND at 100 Hz: every other COMMAND is the timer's.
        const QString pty = sim.start({"--pty", "--telemetry-hz", "50"});
        FixedSource source;
        Session session(source);
        std::size_t forceCommands = 0;
        connect(&session, &Session::commandSent, [&](const Command& c, qint64) {
            forceCommands += (c.flags & kFlagFeasible) ? 1 : 0;
        });
        QVERIFY(session.start(configFor(pty)));
        QTRY_COMPARE_WITH_TIMEOUT(session.state(), SessionState::Streaming, 3000);
        runFor(1000);
        const LinkStats& s = session.stats();
        QVERIFY2(forceCommands > 50, qPrintable(QString::number(forceCommands)));
        // One sample per COMMAND with forces, the timer's as well as the handler's.
        QCOMPARE(s.processingUs.count(), std::min(forceCommands, LatencyWindow::kSize));
        // Each is the age of the TELEMETRY the forces came from: half of them
        // about 10 ms (written by the timer between two TELEMETRY 20 ms apart).
        QVERIFY2(s.processingUs.max() >= 5'000, qPrintable(QString::number(s.processingUs.max())));
        session.close();
        sim.stop();
    }

    void noForceBeforeTheFingertipsSettle() {
        SimProcess sim;
        const QString pty = sim.start({"--pty"});
        FixedSource source;
        Session session(source);
        QList<Telemetry> seen;
        connect(&session, &Session::telemetryReceived,
                [&](const Telemetry& t, qint64) { seen << t; });
        int forces = 0, forcesOutsideStreaming = 0, targetCommands = 0, badTargetCommands = 0;
        double worstMoveM = 0;
        connect(&session, &Session::commandSent, [&](const Command& c, qint64) {
            if (!(c.flags & kFlagFeasible)) {
                // Approach and settle: the targets with zero forces.
                ++targetCommands;
                badTargetCommands += c.tipsM == source.targets && c.forcesN == Floats9{} ? 0 : 1;
                return;
            }
            ++forces;
            forcesOutsideStreaming += session.state() == SessionState::Streaming ? 0 : 1;
            // The newest TELEMETRY and the one before: written from the TELEMETRY
            // handler, the newest is not yet passed on; from the timer, it is.
            const Telemetry& now = session.lastTelemetry();
            const bool fromHandler = seen.isEmpty() || seen.last().tUs != now.tUs;
            if (seen.size() < (fromHandler ? 1 : 2)) {
                worstMoveM = std::numeric_limits<double>::infinity();
                return;
            }
            const Telemetry& before = fromHandler ? seen.last() : seen[seen.size() - 2];
            for (int f = 0; f < 3; ++f) {
                double d2 = 0;
                for (int k = 0; k < 3; ++k)
                    d2 += std::pow(double(now.tipsM[3 * f + k]) - before.tipsM[3 * f + k], 2);
                worstMoveM = std::max(worstMoveM, std::sqrt(d2));
            }
        });
        QVERIFY(session.start(configFor(pty)));
        QTRY_COMPARE_WITH_TIMEOUT(session.state(), SessionState::Streaming, 3000);
        runFor(300);
        QVERIFY2(forces > 20, qPrintable(QString::number(forces)));
        QCOMPARE(forcesOutsideStreaming, 0);
        QVERIFY(targetCommands > 0);
        QCOMPARE(badTargetCommands, 0);
        // Forces only once no fingertip moved 0.05 mm (the default settle
        // tolerance) between two frames. Without the wait the first went out as
        // the approach ended, the fingers still moving 1.25 mm per frame.
        QVERIFY2(worstMoveM < 0.05e-3, qPrintable(QString::number(worstMoveM)));
        session.close();
        QCOMPARE(sim.stop().value("forces"), forces);
    }

    void settledOncePerApproach() {
        // A source that records the hooks around the settle.
        struct Recorder : FixedSource {
            Session* session = nullptr;
            int approaches = 0, settles = 0, computedAtSettle = -1;
            Telemetry settledAt;
            void onApproach() override { ++approaches; }
            QString onSettled(const Telemetry& t) override {
                ++settles;
                settledAt = t;
                computedAtSettle = computed;
                return QStringLiteral("taken here");
            }
        } source;
        SimProcess sim;
        const QString pty = sim.start({"--pty"});
        Session session(source);
        SessionProbe probe(session);
        QList<Telemetry> seen;
        connect(&session, &Session::telemetryReceived,
                [&](const Telemetry& t, qint64) { seen << t; });
        Verdict whileSettling;
        QString explained;
        connect(&session, &Session::stateChanged, [&](SessionState s) {
            if (s != SessionState::Settling) return;
            whileSettling = session.withheld();
            explained = source.explain(whileSettling);
        });
        QVERIFY(session.start(configFor(pty)));
        QTRY_COMPARE_WITH_TIMEOUT(session.state(), SessionState::Streaming, 3000);
        QCOMPARE(source.approaches, 1);
        QCOMPARE(source.settles, 1);
        QCOMPARE(source.computedAtSettle, 0);  // no compute() before the settle
        QCOMPARE(whileSettling.reason, Withheld::Settling);
        QCOMPARE(explained, QString("waiting for the fingertips to settle"));
        QVERIFY2(
            probe.notices
                    .filter(QRegularExpression("^fingertips settled after \\d+ ms: taken here$"))
                    .size() == 1,
            qPrintable(probe.notices.join('\n')));
        // The frame it settled in moved less than the 0.05 mm default from the one before.
        qsizetype at = -1;
        for (qsizetype i = 1; i < seen.size() && at < 0; ++i)
            if (seen[i].tUs == source.settledAt.tUs) at = i;
        QVERIFY(at > 0);
        for (int k = 0; k < 9; ++k)
            QVERIFY(std::abs(double(seen[at].tipsM[k]) - seen[at - 1].tipsM[k]) < 0.05e-3);
        // A new approach (after ESTOP, stream() again): the hooks once more.
        session.emergencyStop();
        session.stream();
        QTRY_COMPARE_WITH_TIMEOUT(session.state(), SessionState::Streaming, 3000);
        QCOMPARE(source.approaches, 2);
        QCOMPARE(source.settles, 2);
        session.close();
        sim.stop();
    }

    void rateCappedByBaud() {
        SimProcess sim;
        const QString pty = sim.start({"--pty"});
        FixedSource source;
        Session session(source);
        SessionProbe probe(session);
        QVERIFY(session.start(configFor(pty, 500, 115200)));
        QCOMPARE(session.rateHz(), 137);
        QVERIFY(probe.said("137 Hz"));
        QVERIFY(probe.said("84 bytes"));
    }

    void noHandAnswered() {
        // A pty with nobody on the other end.
        const int master = posix_openpt(O_RDWR | O_NOCTTY);
        QVERIFY(master >= 0 && grantpt(master) == 0 && unlockpt(master) == 0);
        const QString pty = QString::fromLocal8Bit(ptsname(master));
        FixedSource source;
        Session session(source);
        QSignalSpy spy(&session, &Session::noHandAnswered);
        QElapsedTimer t;
        t.start();
        QVERIFY(session.start(configFor(pty)));
        QVERIFY(spy.wait(4000));
        // Three HELLOs 500 ms apart, then the report: 1.5 s, with slack for a busy machine.
        QVERIFY2(t.elapsed() >= 1400 && t.elapsed() <= 2500,
                 qPrintable(QString::number(t.elapsed())));
        QCOMPARE(session.stats().hellosSent, std::uint64_t(4));  // the fourth keeps trying
        QCOMPARE(session.state(), SessionState::Reconnecting);
        session.close();
        ::close(master);
    }

    void emergencyStop() {
        SimProcess sim;
        const QString pty = sim.start({"--pty"});
        FixedSource source;
        Session session(source);
        SessionProbe probe(session);
        QVERIFY(session.start(configFor(pty)));
        QTRY_COMPARE_WITH_TIMEOUT(session.state(), SessionState::Streaming, 3000);
        session.emergencyStop();
        QCOMPARE(session.state(), SessionState::Stopped);
        QTRY_VERIFY_WITH_TIMEOUT(probe.said("acknowledged the emergency stop"), 1000);
        QTRY_VERIFY_WITH_TIMEOUT(session.lastTelemetry().status & kStatusRelaxed, 1000);
        const auto commands = session.stats().commandsSent;
        runFor(300);  // no commands after ESTOP, heartbeats keep the link alive
        QCOMPARE(session.stats().commandsSent, commands);
        QVERIFY(session.stats().heartbeatsSent >= 5);
        session.stream();  // a new HELLO re-arms the hand, then the approach
        QTRY_COMPARE_WITH_TIMEOUT(session.state(), SessionState::Streaming, 3000);
        QVERIFY(!(session.lastTelemetry().status & kStatusRelaxed));
        session.emergencyStop();
        session.close();  // not commanding any more: no second ESTOP
        const auto c = sim.stop();
        QCOMPARE(c.value("estops"), 2);
        QCOMPARE(c.value("hellos"), 2);
        QCOMPARE(c.value("watchdog"), 0);
    }

    void connectThenStream() {
        auto&& [sim, pty, source, session, probe] = SimSession({"--pty"});
        QVERIFY(session.start(holdingConfigFor(pty)));
        QTRY_COMPARE_WITH_TIMEOUT(session.state(), SessionState::Holding, 2000);
        QTest::qWait(300);  // connected and idle: heartbeats only
        QCOMPARE(session.stats().commandsSent, std::uint64_t(0));
        QVERIFY(session.stats().heartbeatsSent >= 5);
        session.stream();
        QTRY_COMPARE_WITH_TIMEOUT(session.state(), SessionState::Streaming, 3000);
        session.close();
        const auto c = sim.stop();
        QCOMPARE(c.value("hellos"), 1);
        QCOMPARE(c.value("watchdog"), 0);
    }

    void incompatibleHandRefusesToStream_data() {
        QTest::addColumn<QStringList>("simArgs");
        QTest::addColumn<QString>("reason");
        QTest::newRow("version") << QStringList{"--protocol-version", "2"}
                                 << "protocol version 2, expected 1";
        QTest::newRow("fingers") << QStringList{"--fingers", "4"} << "4 fingers, expected 3";
        QTest::newRow("max_force")
            << QStringList{"--max-force", "0"} << "max_force 0 N for finger 1";
    }

    void incompatibleHandRefusesToStream() {
        QFETCH(QStringList, simArgs);
        QFETCH(QString, reason);
        auto&& [sim, pty, source, session, probe] = SimSession(QStringList{"--pty"} + simArgs);
        // As the GUI connects: Stream comes from the user.
        QVERIFY(session.start(holdingConfigFor(pty)));
        QTRY_COMPARE_WITH_TIMEOUT(session.state(), SessionState::Incompatible, 2000);
        QVERIFY2(probe.said(reason), qPrintable(probe.notices.join('\n')));
        QVERIFY(session.incompatibility().contains(reason));
        session.stream();
        QCOMPARE(session.state(), SessionState::Incompatible);
        QVERIFY(probe.said("not streaming: " + session.incompatibility()));
        runFor(300);
        QCOMPARE(session.state(), SessionState::Incompatible);
        QCOMPARE(session.stats().commandsSent, std::uint64_t(0));
        session.close();
        const auto c = sim.stop();
        QCOMPARE(c.value("commands"), 0);
        QCOMPARE(c.value("estops"), 0);
    }
};

QTEST_GUILESS_MAIN(TestSession)
#include "tst_hw_session.moc"
