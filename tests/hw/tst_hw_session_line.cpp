// The host session against trigrasp-handsim: what goes on the line. A line
// that does not drain, ESTOP ahead of what is queued, the delimiter after
// open, faults counted and survived, over-limit forces never sent.
#include <fcntl.h>
#include <unistd.h>

#include <QTest>
#include <cmath>
#include <cstdlib>

#include "FixedSource.h"
#include "SessionHelpers.h"
#include "SessionProbe.h"
#include "SimProcess.h"
#include "SimSession.h"
#include "hw/codec/ForceLimit.h"
#include "hw/link/Session.h"

using namespace trigrasp::hw;

class TestSessionLine : public QObject {
    Q_OBJECT
private slots:
    void aLineThatDoesNotDrainSkipsCommands() {
        // 0.5 s after HELLO the hand stops reading for 2 s; it keeps streaming
        // TELEMETRY. The pty holds about 20 KB (250 COMMANDs): at the 1000 Hz
        // asked for (250-1000 Hz on a busy machine) it is full within 1 s.
        auto&& [sim, pty, source, session, probe] =
            SimSession({"--pty", "--noread-at", "0.5", "--noread-ms", "2000"});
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
        auto&& [sim, pty, source, session, probe] =
            SimSession({"--pty", "--noread-at", "0.5", "--noread-ms", "1500"});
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

QTEST_GUILESS_MAIN(TestSessionLine)
#include "tst_hw_session_line.moc"
