// The host session against trigrasp-handsim over a pseudo-terminal:
// handshake, approach, streaming, rate cap, host watchdog, reconnect, ESTOP,
// faults counted and survived, over-limit forces never sent.
#include <fcntl.h>
#include <unistd.h>

#include <QDir>
#include <QRegularExpression>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>
#include <cmath>
#include <cstdlib>
#include <limits>

#include "FixedSource.h"
#include "SessionProbe.h"
#include "SimProcess.h"
#include "hw/codec/ForceLimit.h"
#include "hw/link/Session.h"

using namespace trigrasp::hw;

namespace {

SessionConfig configFor(const QString& port, int rateHz = 100, int baud = 115200) {
    SessionConfig c;
    c.port = port;
    c.rateHz = rateHz;
    c.baud = baud;
    return c;
}

void runFor(int ms) {
    QElapsedTimer t;
    t.start();
    while (t.elapsed() < ms) QTest::qWait(5);
}

}  // namespace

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
        SimProcess sim;
        const QString pty = sim.start({"--pty"});
        FixedSource source;
        Session session(source);
        SessionConfig config = configFor(pty);
        config.streamOnConnect =
            false;  // heartbeats only: the case with no COMMAND to fill the gaps
        QVERIFY(session.start(config));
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
        SimProcess sim;
        const QString pty = sim.start({"--pty"});
        FixedSource source;
        Session session(source);
        SessionConfig config = configFor(pty);
        config.streamOnConnect = false;
        QVERIFY(session.start(config));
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
        SimProcess sim;
        const QString pty = sim.start(QStringList{"--pty"} + simArgs);
        FixedSource source;
        Session session(source);
        SessionProbe probe(session);
        SessionConfig config = configFor(pty);
        config.streamOnConnect = false;  // as the GUI connects: Stream comes from the user
        QVERIFY(session.start(config));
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

    void hostWatchdogAndReconnect() {
        SimProcess sim;
        // The hand goes silent for 600 ms, 0.5 s after the first HELLO.
        const QString pty = sim.start({"--pty", "--stall-at", "0.5", "--stall-ms", "600"});
        FixedSource source;
        Session session(source);
        SessionProbe probe(session);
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
        SimProcess sim;
        // 0.5 s after the first HELLO the hand's frames stop reaching the host
        // for 800 ms; the hand still hears the host (its watchdog stays fed).
        const QString pty = sim.start({"--pty", "--mute-at", "0.5", "--mute-ms", "800"});
        FixedSource source;
        Session session(source);
        SessionProbe probe(session);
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

    void aLineThatDoesNotDrainSkipsCommands() {
        SimProcess sim;
        // 0.5 s after HELLO the hand stops reading for 2 s; it keeps streaming
        // TELEMETRY. The pty holds about 20 KB (250 COMMANDs): at the 1000 Hz
        // asked for (250-1000 Hz on a busy machine) it is full within 1 s.
        const QString pty = sim.start({"--pty", "--noread-at", "0.5", "--noread-ms", "2000"});
        FixedSource source;
        Session session(source);
        SessionProbe probe(session);
        QVERIFY(session.start(configFor(pty, 1000, 1000000)));
        QCOMPARE(session.rateHz(), 1000);
        QTRY_COMPARE_WITH_TIMEOUT(session.state(), SessionState::Streaming, 3000);
        runFor(2800);  // past the 2 s without reading
        // A full output buffer is a slow line, not a lost device.
        QVERIFY2(!probe.said("lost the port"), qPrintable(probe.notices.join('\n')));
        QCOMPARE(probe.enteredAt(SessionState::WaitingForDevice), qint64(-1));
        QCOMPARE(session.state(), SessionState::Streaming);
        QVERIFY(probe.said("the line is not draining"));
        QTRY_VERIFY_WITH_TIMEOUT(probe.said("the line drains again"), 1000);
        const LinkStats& s = session.stats();
        QVERIFY2(s.commandsSkipped > 100, qPrintable(QString::number(s.commandsSkipped)));
        const auto sent = s.commandsSent;
        session.close();
        const auto c = sim.stop();
        // Each frame went out whole and in order: nothing cut, nothing lost.
        QCOMPARE(c.value("bad_frames"), 0);
        QCOMPARE(c.value("lost"), 0);
        QCOMPARE(c.value("commands"), qint64(sent));
    }

    void estopGoesBeforeWhatIsQueued() {
        SimProcess sim;
        const QString pty = sim.start({"--pty", "--noread-at", "0.5", "--noread-ms", "1500"});
        FixedSource source;
        Session session(source);
        SessionProbe probe(session);
        QVERIFY(session.start(configFor(pty, 1000, 1000000)));
        QTRY_COMPARE_WITH_TIMEOUT(session.state(), SessionState::Streaming, 3000);
        QTRY_VERIFY_WITH_TIMEOUT(probe.said("the line is not draining"), 2500);
        const auto sent = session.stats().commandsSent;
        session.emergencyStop();
        QTRY_VERIFY_WITH_TIMEOUT(probe.said("acknowledged the emergency stop"), 3000);
        session.close();
        const auto c = sim.stop();
        QCOMPARE(c.value("estops"), 1);
        // The COMMANDs queued in the line were discarded, not sent before the ESTOP.
        QVERIFY2(c.value("commands") < qint64(sent) - 100,
                 qPrintable(QString("%1 of %2").arg(c.value("commands")).arg(sent)));
        // A frame the discard cut short ends at the delimiter in front of the
        // ESTOP: dropped by the hand (at most that one), the ESTOP decoded.
        QVERIFY2(c.value("bad_frames") <= 1, qPrintable(sim.stderrText()));
    }

    void delimiterFirstAfterOpen() {
        const int master = posix_openpt(O_RDWR | O_NOCTTY | O_NONBLOCK);
        QVERIFY(master >= 0 && grantpt(master) == 0 && unlockpt(master) == 0);
        const QString pty = QString::fromLocal8Bit(ptsname(master));
        auto readAll = [&] {
            QByteArray got;
            char buf[512];
            for (int i = 0; i < 20; ++i) {
                QTest::qWait(5);
                ssize_t n;
                while ((n = ::read(master, buf, sizeof buf)) > 0) got.append(buf, n);
            }
            return got;
        };
        SerialLink link;
        QString error;
        QVERIFY2(link.open(pty, 115200, error), qPrintable(error));
        QVERIFY(link.send(makeHeartbeat()) >= 0);
        QVERIFY(link.send(makeHeartbeat()) >= 0);
        // The first frame after open ends whatever the hand's decoder held:
        // 00, then HEARTBEAT seq 0 and seq 1.
        QByteArray expected(1, '\0');
        std::uint8_t buf[kMaxWireFrame];
        for (std::uint16_t seq : {0, 1})
            expected.append(reinterpret_cast<const char*>(buf),
                            qsizetype(encodeFrame(makeHeartbeat(), seq, buf)));
        QCOMPARE(readAll().toHex(' '), expected.toHex(' '));
        // On a line that drains ESTOP discards nothing and needs no delimiter.
        QVERIFY(link.send(makeEstop()) >= 0);
        const QByteArray estop = readAll();
        QVERIFY2(!estop.startsWith('\0') && estop.endsWith('\0'), estop.toHex(' ').constData());
        // (Behind a backlog it discards and leads with 00: estopGoesBeforeWhatIsQueued.)
        link.close();
        ::close(master);
    }

    void faultsCountedAndSurvived() {
        SimProcess sim;
        const QString pty =
            sim.start({"--pty", "--corrupt", "0.05", "--drop", "0.05", "--seed", "3"});
        FixedSource source;
        Session session(source);
        QVERIFY(session.start(configFor(pty)));
        QTRY_COMPARE_WITH_TIMEOUT(session.state(), SessionState::Streaming, 4000);
        runFor(1500);
        QVERIFY(session.commanding());
        const LinkStats& s = session.stats();
        session.close();
        const auto c = sim.stop();
        QVERIFY2(c.value("corrupted") > 0 && c.value("dropped") > 0, qPrintable(sim.stderrText()));
        // Each corrupted frame fails its check (a flipped bit may split it in two).
        QVERIFY(s.badFrames >= std::uint64_t(c.value("corrupted")) * 9 / 10);
        QVERIFY(s.crcErrors > 0);
        // Dropped and corrupted frames show up as seq gaps.
        QVERIFY(s.lost > 0);
        QVERIFY(s.lost <= std::uint64_t(c.value("dropped") + c.value("corrupted")));
    }

    void overLimitNeverSent() {
        SimProcess sim;
        const QString pty = sim.start({"--pty", "--max-force", "2"});
        FixedSource source;
        source.forces = {1.0f, 0.0f, 0.0f, 0.0f, 2.5f,
                         0.0f, 0.0f, 0.0f, 1.0f};  // finger 2 over 2 N
        Session session(source);
        SessionProbe probe(session);
        int forceCommands = 0;
        connect(&session, &Session::commandSent, [&](const Command& c, qint64) {
            if (c.flags & kFlagFeasible) ++forceCommands;
            QVERIFY(firstFingerOverLimit(c.forcesN, {2.0f, 2.0f, 2.0f}) < 0);
        });
        QVERIFY(session.start(configFor(pty)));
        QTRY_COMPARE_WITH_TIMEOUT(session.state(), SessionState::Streaming, 3000);
        runFor(400);
        QCOMPARE(forceCommands, 0);
        QVERIFY(source.computed > 10);
        QVERIFY(session.stats().commandsWithheld > 10);
        QCOMPARE(session.withheld().reason, Withheld::OverLimit);
        QVERIFY(probe.said("finger 2"));
        QVERIFY(probe.said("HEARTBEAT"));
        // Just above the limit once rounded to binary32: still withheld, never scaled.
        source.forces = {0.0f, 0.0f, 0.0f, 0.0f, std::nextafter(2.0f, 3.0f),
                         0.0f, 0.0f, 0.0f, 0.0f};
        runFor(200);
        QCOMPARE(forceCommands, 0);
        source.forces = {0.0f, 0.0f, 0.0f, 0.0f, 2.0f,
                         0.0f, 0.0f, 0.0f, 0.0f};  // exactly at the limit: sent
        QTRY_VERIFY_WITH_TIMEOUT(forceCommands > 5, 1000);
        session.close();
        const auto c = sim.stop();
        QCOMPARE(c.value("refused"), 0);
        QCOMPARE(c.value("watchdog"), 0);  // heartbeats kept the hand armed
    }
};

QTEST_GUILESS_MAIN(TestSession)
#include "tst_hw_session.moc"
