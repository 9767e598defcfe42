// The DYNAMIXEL backend against trigrasp-dxlsim over a pseudo-terminal: the
// connect sequence (pings, mode and watchdog before any goal), streaming
// forces as joint currents, the physics of those currents, and the faults:
// junk and lost bytes, a hardware error, a silent servo, a bus that stops
// answering; and torque off at close.
#include <QEventLoop>
#include <QFile>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>
#include <QTimer>
#include <algorithm>

#include "BoxGrasp.h"
#include "ServoSetupChecks.h"
#include "SimProcess.h"
#include "ToyHand.h"
#include "hw/dxllink/DxlSession.h"
#include "hw/link/Clock.h"
#include "hw/teleop/TeleopLoop.h"

using namespace trigrasp::hw;
using trigrasp::grasp::Triple;
using trigrasp::grasp::Vec3;

namespace {

// An event loop without sleeps (QTest::qWait sleeps 10 ms between rounds,
// which would stretch every setup step's round trip to 10 ms).
void runFor(int ms) {
    QEventLoop loop;
    QTimer::singleShot(ms, &loop, &QEventLoop::quit);
    loop.exec();
}

struct Rig {
    explicit Rig(double stiffness = 20.0)
        : hand(boxGraspSpec()),
          servos(ToyHand::servos(stiffness)),
          loop(boxGraspSpec(), boxLoad()),
          session(loop, hand, servos) {
        loop.setMode(TeleopMode::Drive);
        QObject::connect(&session, &DxlSession::notice,
                         [this](NoticeLevel, const QString& t) { notices << t; });
    }
    /// Sim arguments that start every servo where the toy hand's IK puts the planned grasp.
    QStringList simArgs(QStringList extra = {}) const {
        double q[9];
        int bad = -1;
        hand.reach(loop.planned().tipsInitial(), q, bad);
        QStringList a{"--pty"};
        for (const ServoChannel& s : servos)
            a << "--servo"
              << QString("%1:XM430-W350:%2").arg(s.id).arg(std::lround(s.ticksOf(q[s.qIndex])));
        return a + extra;
    }
    DxlConfig config(const QString& pty, int rate = 100) const {
        DxlConfig c;
        c.port = pty;
        c.rateHz = rate;
        return c;
    }
    /// SIM started with simArgs(EXTRA), then the session on its port.
    bool start(SimProcess& sim, const QStringList& extra = {}) {
        return session.start(config(sim.start(simArgs(extra))));
    }
    bool said(const QString& part) const {
        for (const QString& n : notices)
            if (n.contains(part)) return true;
        return false;
    }
    ToyHand hand;
    std::vector<ServoChannel> servos;
    TeleopLoop loop;
    DxlSession session;
    QStringList notices;
};

}  // namespace

class TestDxlSession : public QObject {
    Q_OBJECT
private slots:
    void connectsStreamsAndRelaxesAtClose() {
        SimProcess sim("trigrasp-dxlsim");
        Rig rig;
        const QString pty = sim.start(rig.simArgs());
        QVERIFY(!pty.isEmpty());
        QElapsedTimer clock;
        clock.start();
        QVERIFY(rig.session.start(rig.config(pty)));
        QTRY_VERIFY_WITH_TIMEOUT(rig.session.state() != DxlState::Connecting, 3000);
        qInfo("connected in %lld ms, %llu setup steps sent again", (long long)clock.elapsed(),
              (unsigned long long)rig.session.stats().setupRetries);
        QTRY_COMPARE_WITH_TIMEOUT(rig.session.state(), DxlState::Streaming, 3000);
        QTRY_VERIFY_WITH_TIMEOUT(rig.session.stats().forceFrames > 50, 3000);
        qInfo("incomplete frames %llu of %llu",
              (unsigned long long)rig.session.stats().incompleteFrames,
              (unsigned long long)rig.session.stats().syncReads);
        qInfo("SYNC READ reply to SYNC WRITE: median %.0f us over %zu frames",
              rig.session.stats().replyToWriteUs.median(),
              rig.session.stats().replyToWriteUs.count());
        QVERIFY2(rig.session.stats().replyToWriteUs.median() < 1000.0,
                 "a SYNC WRITE follows its SYNC READ at once");
        rig.session.close();
        const auto c = sim.stop();
        compareSafeServoSetup(c);
        if (QTest::currentTestFailed()) return;
        QCOMPARE(c.value("bad_packets"), 0);
        QCOMPARE(c.value("torque_on"), 9);
        QCOMPARE(c.value("torque_on_at_exit"), 0);
        QVERIFY(c.value("sync_writes") >= qint64(rig.session.stats().syncWrites));
    }

    void currentsBalanceTheWeight() {
        // The currents the servos receive, turned back into fingertip forces by
        // J^-T at the joint values they report, carry the box's weight.
        QTemporaryDir dir;
        const QString record = dir.filePath("goals.csv");
        SimProcess sim("trigrasp-dxlsim");
        Rig rig;
        QVERIFY(rig.start(sim, {"--record", record}));
        QTRY_VERIFY_WITH_TIMEOUT(rig.session.stats().forceFrames > 100, 4000);
        rig.session.close();
        sim.stop();
        QFile f(record);
        QVERIFY(f.open(QIODevice::ReadOnly));
        const QList<QByteArray> lines = f.readAll().split('\n');
        // The last SYNC WRITE with forces: nine lines of one time stamp, torque on,
        // neither the close's zero currents nor a positions-only frame's limits.
        std::array<double, 9> amps{}, q{};
        int found = 0;
        QByteArray stamp;
        std::array<int, 9> units{};
        for (qsizetype i = lines.size() - 1; i > 0 && found < 9; --i) {
            const QList<QByteArray> v = lines[i].split(',');
            if (v.size() != 6) continue;
            if (v[0] != stamp) {
                stamp = v[0];
                found = 0;
            }
            const int id = v[1].toInt();
            if (v[5] != "1" || id < 1 || id > 9) continue;
            const ServoChannel& s = rig.servos[id - 1];
            units[id - 1] = v[2].toInt();
            amps[id - 1] = units[id - 1] * s.ampsPerUnit();
            q[id - 1] = s.jointOf(v[4].toInt());
            if (++found == 9) {
                const bool zero =
                    std::all_of(units.begin(), units.end(), [](int u) { return u == 0; });
                const bool limits =
                    std::all_of(units.begin(), units.end(), [](int u) { return u == 1193; });
                if (zero || limits) found = 0;
            }
        }
        QCOMPARE(found, 9);
        Vec3 total = Vec3::Zero();
        double quantumN = 0;
        for (int j = 0; j < 3; ++j) {
            const Eigen::Matrix3d J = rig.hand.jacobian(j, q.data() + 3 * j);
            // Goal currents are magnitudes: the torque's sign is the finger's
            // planned force's, through J^T.
            const Eigen::Vector3d planned = J.transpose() * rig.loop.solution().finalForce[j];
            Eigen::Vector3d tau;
            for (int k = 0; k < 3; ++k) {
                const ServoChannel& s = rig.servos[3 * j + k];
                tau[k] = (planned[k] < 0 ? -1 : 1) * amps[3 * j + k] * s.torqueConstantNmPerA;
            }
            const Eigen::Matrix3d JinvT = J.transpose().inverse();
            total += JinvT * tau;
            // Half a current unit of torque on each joint, through J^-T.
            const double halfUnitNm =
                0.5 * rig.servos[0].ampsPerUnit() * rig.servos[0].torqueConstantNmPerA;
            quantumN += JinvT.cwiseAbs().rowwise().sum().maxCoeff() * halfUnitNm;
        }
        const double weightN = boxLoad().massKg * 9.81;
        qInfo(
            "fingertip forces from the currents: sum (%.4f, %.4f, %.4f) N, weight %.4f N, quantum "
            "%.4f N",
            total.x(), total.y(), total.z(), weightN, quantumN);
        QVERIFY2(std::abs(total.z() - weightN) <= quantumN + 1e-9,
                 qPrintable(QString("sum %1 N up, weight %2 N, quantum %3 N")
                                .arg(total.z())
                                .arg(weightN)
                                .arg(quantumN)));
        QVERIFY(std::abs(total.x()) <= quantumN + 1e-9 && std::abs(total.y()) <= quantumN + 1e-9);
    }

    void survivesJunkAndLostBytes() {
        SimProcess sim("trigrasp-dxlsim");
        Rig rig;
        QVERIFY(rig.start(sim, {"--junk-p", "0.05", "--drop-p", "0.01", "--corrupt-p", "0.01"}));
        QTRY_COMPARE_WITH_TIMEOUT(rig.session.state(), DxlState::Streaming, 5000);
        const auto writesBefore = rig.session.stats().syncWrites;
        const auto framesBefore = rig.session.stats().syncReads;
        runFor(2000);
        // Each frame starts with its SYNC READ; at least 80 % of the frames
        // carry a SYNC WRITE despite the junk. The frames themselves come as
        // fast as this machine's timers let them: at 100 Hz for 2 s, at least
        // half of the 200 even on a loaded machine.
        const auto writes = rig.session.stats().syncWrites - writesBefore;
        const auto frames = rig.session.stats().syncReads - framesBefore;
        QVERIFY2(frames >= 100, qPrintable(QString("%1 frames in 2 s").arg(frames)));
        QVERIFY2(5 * writes >= 4 * frames,
                 qPrintable(QString("%1 SYNC WRITEs in %2 frames").arg(writes).arg(frames)));
        QVERIFY(rig.session.decoderStats().badPackets() + rig.session.decoderStats().junkBytes > 0);
        rig.session.close();
        const auto c = sim.stop();
        QCOMPARE(c.value("torque_on_at_exit"), 0);
        QCOMPARE(c.value("goal_current_over_limit"), 0);
    }

    void hardwareErrorStopsForcesAndNamesTheServo() {
        SimProcess sim("trigrasp-dxlsim");
        Rig rig;
        QVERIFY(rig.start(sim, {"--hw-error-id", "5", "--hw-error-at", "3.0"}));
        QTRY_VERIFY_WITH_TIMEOUT(rig.said("servo 5 (joint f2_j2): hardware error (Overload Error)"),
                                 6000);
        const auto forces = rig.session.stats().forceFrames;
        runFor(300);
        QCOMPARE(rig.session.stats().forceFrames, forces);
        qInfo("state %s, sync writes %llu, force frames %llu, position frames %llu; %s",
              qPrintable(DxlSession::stateName(rig.session.state())),
              (unsigned long long)rig.session.stats().syncWrites,
              (unsigned long long)rig.session.stats().forceFrames,
              (unsigned long long)rig.session.stats().positionFrames,
              qPrintable(rig.notices.join(" | ")));
        QVERIFY(rig.session.stats().positionFrames > 0);
        rig.session.close();
        sim.stop();
    }

    void silentServoMakesItReconnect() {
        SimProcess sim("trigrasp-dxlsim");
        Rig rig;
        QVERIFY(rig.start(sim, {"--silent-id", "7", "--silent-at", "3.0"}));
        QTRY_COMPARE_WITH_TIMEOUT(rig.session.state(), DxlState::Streaming, 3000);
        QTRY_VERIFY_WITH_TIMEOUT(rig.said("servo 7 (joint f3_j1) missed 3 frames in a row"), 6000);
        QTRY_COMPARE_WITH_TIMEOUT(rig.session.state(), DxlState::Reconnecting, 1000);
        rig.session.close();
        sim.stop();
    }

    void goalsStopWhenTheBusFallsSilentAndResume() {
        SimProcess sim("trigrasp-dxlsim");
        Rig rig;
        const QString pty = sim.start(rig.simArgs({"--mute-at", "3.0", "--mute-ms", "1500"}));
        // The host's times of the last status it read and of each SYNC WRITE.
        qint64 lastStatusUs = 0, lastWriteUs = 0, reconnectingUs = 0;
        QObject::connect(&rig.session, &DxlSession::frameWritten, [&](const DxlFrame& f) {
            lastWriteUs = f.hostUs;
            // The frame's TELEMETRY time is its last status's (32-bit microseconds).
            lastStatusUs = f.hostUs - qint64(std::uint32_t(f.hostUs) - f.measured.tUs);
        });
        QObject::connect(&rig.session, &DxlSession::stateChanged, [&](DxlState s) {
            if (s == DxlState::Reconnecting && reconnectingUs == 0) reconnectingUs = monotonicUs();
        });
        QVERIFY(rig.session.start(rig.config(pty)));
        QTRY_COMPARE_WITH_TIMEOUT(rig.session.state(), DxlState::Streaming, 3000);
        QTRY_COMPARE_WITH_TIMEOUT(rig.session.state(), DxlState::Reconnecting, 5000);
        // Commands stop within 250 ms of the bus falling silent: no SYNC WRITE
        // later than that after the last status, and the session gave up on
        // the bus (every goal stopped) within it.
        QVERIFY2(lastWriteUs - lastStatusUs <= 250'000,
                 qPrintable(QString("last SYNC WRITE %1 ms after the last status")
                                .arg((lastWriteUs - lastStatusUs) / 1000.0)));
        QVERIFY2(reconnectingUs - lastStatusUs <= 250'000,
                 qPrintable(QString("goals stopped %1 ms after the last status")
                                .arg((reconnectingUs - lastStatusUs) / 1000.0)));
        const auto writes = rig.session.stats().syncWrites;
        runFor(500);
        QCOMPARE(rig.session.stats().syncWrites, writes);  // no goal while the servos are silent
        QTRY_COMPARE_WITH_TIMEOUT(rig.session.state(), DxlState::Streaming, 5000);
        QCOMPARE(rig.session.stats().reconnects, 1u);
        rig.session.close();
        const auto c = sim.stop();
        QCOMPARE(c.value("torque_on_at_exit"), 0);
    }

    void wrongModelIsRefused() {
        SimProcess sim("trigrasp-dxlsim");
        Rig rig;
        QStringList args = rig.simArgs();
        args[args.indexOf("--servo") + 1] = "1:XM430-W210";
        const QString pty = sim.start(args);
        QVERIFY(rig.session.start(rig.config(pty)));
        QTRY_VERIFY_WITH_TIMEOUT(
            rig.said("servo 1 (joint f1_j1) is model 1030 (XM430-W210), the hand file says "
                     "XM430-W350 (1020)"),
            2000);
        QVERIFY(rig.session.stats().syncWrites == 0);
        rig.session.close();
        const auto c = sim.stop();
        QCOMPARE(c.value("torque_on"), 0);
    }
};

QTEST_GUILESS_MAIN(TestDxlSession)
#include "tst_hw_dxl_session.moc"
