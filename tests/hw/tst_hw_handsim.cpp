// trigrasp-handsim as firmware would behave: handshake, its 100 ms watchdog,
// ESTOP, its force limit, reaching targets. Over its pty, from a raw client.
#include <QTest>
#include <cmath>
#include <vector>

#include "RawClient.h"
#include "SimProcess.h"

using namespace trigrasp::hw;

namespace {

bool isTelemetry(const Message& m, std::uint8_t mask, std::uint8_t want) {
    return m.type == MsgType::Telemetry && (std::get<Telemetry>(m.body).status & mask) == want;
}

bool handshake(RawClient& c) {
    c.hello();
    bool acked = false;
    return c.readUntil(
        [&](const Message& m) {
            if (m.type == MsgType::Ack) acked = std::get<Ack>(m.body).ackedSeq == 0;
            return m.type == MsgType::HelloAck && acked && m.seq == 0;
        },
        1000);
}

Command commandAt(const Floats9& tips, const Floats9& forces, bool feasible) {
    Command c;
    c.tipsM = tips;
    c.forcesN = forces;
    c.flags = feasible ? kFlagFeasible : 0;
    return c;
}

/// A COMMAND (TIPS, FORCES, FEASIBLE) sent TIMES times over C, each
/// followed by 10 ms of reading; LAST keeps the last TELEMETRY read.
void sendFor(RawClient& c, Telemetry& last, const Floats9& tips, const Floats9& forces,
             bool feasible, int times) {
    for (int i = 0; i < times; ++i) {
        c.send(makeCommand(commandAt(tips, forces, feasible)));
        c.readUntil(
            [&](const Message& m) {
                if (m.type == MsgType::Telemetry) last = std::get<Telemetry>(m.body);
                return false;
            },
            10);
    }
}

}  // namespace

class TestHandSim : public QObject {
    Q_OBJECT
private slots:
    void watchdogTripsAfter100ms() {
        SimProcess sim;
        RawClient c(sim.start({"--pty", "--telemetry-hz", "500"}));
        QVERIFY(c.ok());
        QVERIFY(handshake(c));
        // Fed every 40 ms (as the host does), the watchdog stays quiet.
        bool tripped = false;
        c.heartbeatFor(400, 40, [&](const Message& m) {
            tripped = tripped || isTelemetry(m, kStatusWatchdog, kStatusWatchdog);
        });
        QVERIFY(!tripped);
        const qint64 silentFrom = c.lastSentUs;
        QVERIFY(c.readUntil([](const Message& m) { return isTelemetry(m, 0x03, 0x03); }, 1000));
        const qint64 ms = (monotonicUs() - silentFrom) / 1000;
        // 100 ms of silence, then the next TELEMETRY (2 ms apart) carries bits 0 and 1;
        // the upper bound leaves room for a busy machine.
        QVERIFY2(ms >= 95 && ms <= 200, qPrintable(QString::number(ms)));
        // Relaxed until the next HELLO: a COMMAND does not re-arm it.
        c.send(makeCommand(commandAt({}, {}, false)));
        QVERIFY(c.readUntil([](const Message& m) { return isTelemetry(m, 0x01, 0x01); }, 200));
        QVERIFY(handshake(c));
        QVERIFY(c.readUntil([](const Message& m) { return isTelemetry(m, 0x03, 0x00); }, 200));
        QCOMPARE(sim.stop().value("watchdog"), 1);
    }

    void estopRelaxesAndAcks() {
        SimProcess sim;
        RawClient c(sim.start({"--pty"}));
        QVERIFY(handshake(c));
        c.send(makeEstop());  // seq 1
        QVERIFY(c.readUntil(
            [](const Message& m) {
                return m.type == MsgType::Ack && std::get<Ack>(m.body).ackedSeq == 1;
            },
            500));
        QVERIFY(c.readUntil([](const Message& m) { return isTelemetry(m, 0x01, 0x01); }, 200));
        QCOMPARE(sim.stop().value("estops"), 1);
    }

    void refusesOverForceAndReachesTargets() {
        SimProcess sim;
        RawClient c(sim.start({"--pty", "--max-force", "3"}));
        QVERIFY(handshake(c));
        Telemetry last;
        const Floats9 targets{0.05f, 0.01f, 0.04f, -0.03f, 0.05f, 0.04f, -0.03f, -0.05f, 0.04f};
        sendFor(c, last, targets, {}, false, 30);
        for (int i = 0; i < 9; ++i) QCOMPARE(last.tipsM[i], targets[i]);
        const Floats9 over{0, 0, 0, 3.0f, 0.1f, 0, 0, 0, 0};  // |f2| = 3.0017 N > 3 N
        c.send(makeCommand(commandAt(targets, over, true)));
        QVERIFY(c.readUntil(
            [](const Message& m) { return isTelemetry(m, kStatusOverForce, kStatusOverForce); },
            200));
        const Floats9 ok{0, 0, 0, 3.0f, 0, 0, 0, 0, -2.0f};
        c.send(makeCommand(commandAt(targets, ok, true)));
        QVERIFY(c.readUntil(
            [](const Message& m) {
                return isTelemetry(m, kStatusOverForce, 0) &&
                       std::get<Telemetry>(m.body).forcesN[8] == -2.0f;
            },
            200));
        const auto counters = sim.stop();
        QCOMPARE(counters.value("refused"), 1);
        QCOMPARE(counters.value("lost"), 0);
    }

    void blockedFingerHoldsWhereItIsSent() {
        SimProcess sim;
        RawClient c(sim.start({"--pty", "--tip-offset-mm", "1.5"}));
        QVERIFY(handshake(c));
        const Floats9 targets{0.03f, 0.0f, 0.05f, -0.015f, 0.025f, 0.05f, -0.015f, -0.025f, 0.05f};
        Telemetry last;
        // From rest (x = 60 mm) finger 1 stops 1.5 mm short of its first target; the others reach
        // theirs.
        sendFor(c, last, targets, {}, false, 30);
        const float blockedX = targets[0] + 0.0015f;
        QCOMPARE(last.tipsM[0], blockedX);
        for (int i = 1; i < 9; ++i) QCOMPARE(last.tipsM[i], targets[i]);
        // Sent where it is, with forces (the host following the hand): it stays.
        // (An offset added to every target would move it 1.5 mm per COMMAND.)
        const Floats9 measured = last.tipsM;
        const Floats9 forces{-0.5f, 0, 0, 0.25f, -0.43f, 0, 0.25f, 0.43f, 0};
        sendFor(c, last, measured, forces, true, 20);
        QCOMPARE(last.tipsM[0], blockedX);
        QCOMPARE(last.forcesN[0], forces[0]);
        // Sent further into the object, it stays at the object; sent back out, it goes.
        Floats9 deeper = measured, out = measured;
        deeper[0] = targets[0] - 0.002f;
        out[0] = blockedX + 0.003f;
        sendFor(c, last, deeper, {}, false, 10);
        QCOMPARE(last.tipsM[0], blockedX);
        sendFor(c, last, out, {}, false, 10);
        QCOMPARE(last.tipsM[0], out[0]);
        // The object stays where it is across a new HELLO: sent deeper first, it stops there again.
        QVERIFY(handshake(c));
        sendFor(c, last, deeper, {}, false, 10);
        QCOMPARE(last.tipsM[0], blockedX);
        const auto counters = sim.stop();
        QCOMPARE(counters.value("forces"), 20);  // the COMMANDs with flags bit0, no others
        QCOMPARE(counters.value("commands"), 80);
    }

    void jitterIsInTheReadingOnly() {
        SimProcess sim;
        RawClient c(sim.start({"--pty", "--tip-jitter-mm", "0.2"}));
        QVERIFY(handshake(c));
        std::vector<float> x;
        c.heartbeatFor(100, 20, [&](const Message& m) {
            if (m.type == MsgType::Telemetry) x.push_back(std::get<Telemetry>(m.body).tipsM[0]);
        });
        QVERIFY(x.size() >= 10);  // 200 Hz for 100 ms
        // Finger 1 rests at 60 mm; its reading alternates 0.1 mm above and below. Float
        // spacing at 60 mm is 3.7e-9 m: two roundings stay below 2e-8 m.
        for (std::size_t i = 1; i < x.size(); ++i) {
            QVERIFY2(std::abs(std::abs(x[i] - x[i - 1]) - 0.0002f) < 2e-8f,
                     qPrintable(QString::number(x[i] - x[i - 1])));
            QVERIFY(std::abs((x[i] + x[i - 1]) / 2 - 0.06f) < 2e-8f);
        }
        sim.stop();
    }

    void stallQueuesWhatTheHostSends() {
        SimProcess sim;
        // 200 ms after HELLO the hand neither reads nor sends for 300 ms.
        RawClient c(sim.start({"--pty", "--stall-at", "0.2", "--stall-ms", "300"}));
        QVERIFY(handshake(c));
        // COMMANDs every 10 ms for 700 ms: before, during and after the stall.
        int sent = 0;
        const qint64 end = monotonicUs() + 700'000;
        while (monotonicUs() < end) {
            c.send(makeCommand(commandAt({}, {}, false)));
            ++sent;
            c.readUntil([](const Message&) { return false; }, 10);
        }
        QCOMPARE(c.writeFailures, 0);
        QTest::qWait(50);
        const auto counters = sim.stop();
        // A UART keeps what comes while its owner is busy: every COMMAND arrives, none is lost.
        QCOMPARE(counters.value("commands"), sent);
        QCOMPARE(counters.value("lost"), 0);
        QCOMPARE(counters.value("watchdog"), 1);  // the 300 ms of not reading tripped it
        QCOMPARE(counters.value("write_failures"), 0);
    }

    void rejectsBadOptions() {
        QProcess p;
        p.start(SimProcess().binary(), {"--drop", "2"});
        QVERIFY(p.waitForFinished(3000));
        QCOMPARE(p.exitCode(), 2);
        QVERIFY(p.readAllStandardError().contains("--drop expects a number in [0"));
    }
};

QTEST_GUILESS_MAIN(TestHandSim)
#include "tst_hw_handsim.moc"
