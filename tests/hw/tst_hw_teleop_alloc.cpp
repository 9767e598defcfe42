// The per-frame teleoperation path allocates nothing: TELEMETRY bytes in,
// decoder, GraspTracker, limit check, COMMAND bytes out; also after the grasp
// was taken at the settled fingertips. Counted by replacing the global
// operator new in this test binary. And the loop's grasp: taken where the
// fingertips settled, the plan kept for every approach.
#include <Eigen/Geometry>
#include <QTest>
#include <atomic>
#include <cmath>
#include <cstdlib>
#include <new>

#include "../support/AllocationCounter.h"
#include "BoxGrasp.h"
#include "hw/codec/ForceLimit.h"
#include "hw/codec/FrameDecoder.h"
#include "hw/teleop/TeleopLoop.h"

namespace {
std::atomic<long>& gAllocations = trigrasp::test::allocations;
}

using namespace trigrasp::hw;

namespace {

/// One frame of a small rigid turn (angle 0.02 sin(0.01 i) rad about the
/// vertical axis) of tips0: TELEMETRY bytes, decoded, computed; a COMMAND
/// encoded when it is sent. Returns whether it was.
bool turnStep(TeleopLoop& loop, const Floats9& tips0, int i, FrameDecoder& decoder, Command& c) {
    Telemetry t;
    t.tipsM = tips0;
    const double a = 0.02 * std::sin(0.01 * i);
    for (int f = 0; f < 3; ++f) {
        t.tipsM[3 * f] = float(std::cos(a) * tips0[3 * f] - std::sin(a) * tips0[3 * f + 1]);
        t.tipsM[3 * f + 1] = float(std::sin(a) * tips0[3 * f] + std::cos(a) * tips0[3 * f + 1]);
    }
    std::uint8_t wire[kMaxWireFrame], out[kMaxWireFrame];
    const std::size_t n = encodeFrame(makeTelemetry(t), static_cast<std::uint16_t>(i), wire);
    decoder.feed(wire, n);
    if (!decoder.hasFrame()) return false;
    if (loop.compute(std::get<Telemetry>(decoder.frame().body), c).reason != Withheld::None)
        return false;
    encodeFrame(makeCommand(c), static_cast<std::uint16_t>(i), out);
    return true;
}

/// The box's planned fingertips with finger 1 stopped 1.5 mm short along x
/// (outside, at larger x: its inward normal is -x).
Telemetry stoppedShort(const TeleopLoop& loop) {
    Telemetry t;
    t.tipsM = loop.approachTargets();
    t.tipsM[0] += 0.0015f;
    return t;
}

}  // namespace

class TestTeleopAlloc : public QObject {
    Q_OBJECT
private slots:
    void loopAllocatesNothing() {
        TeleopLoop loop(boxGraspSpec(), boxLoad());
        QVERIFY(loop.tracker().initial().feasible);
        loop.onConnected({10.f, 10.f, 10.f});
        FrameDecoder decoder;
        Telemetry t;
        t.tipsM = loop.approachTargets();
        Command c;
        std::uint8_t wire[kMaxWireFrame], out[kMaxWireFrame];
        int sent = 0;
        auto step = [&](int i) {
            // A small rigid turn of the fingertips about the vertical axis.
            const double a = 0.02 * std::sin(0.01 * i);
            const Floats9 tips0 = loop.approachTargets();
            for (int f = 0; f < 3; ++f) {
                t.tipsM[3 * f] = float(std::cos(a) * tips0[3 * f] - std::sin(a) * tips0[3 * f + 1]);
                t.tipsM[3 * f + 1] =
                    float(std::sin(a) * tips0[3 * f] + std::cos(a) * tips0[3 * f + 1]);
            }
            const std::size_t n =
                encodeFrame(makeTelemetry(t), static_cast<std::uint16_t>(i), wire);
            decoder.feed(wire, n);
            if (!decoder.hasFrame()) return;
            const Verdict v = loop.compute(std::get<Telemetry>(decoder.frame().body), c);
            if (v.reason == Withheld::None) {
                encodeFrame(makeCommand(c), static_cast<std::uint16_t>(i), out);
                ++sent;
            }
        };
        step(0);  // warm-up outside the count
        const long before = gAllocations.load();
        for (int i = 1; i <= 2000; ++i) step(i);
        QCOMPARE(gAllocations.load() - before, 0L);
        QVERIFY2(sent > 1900, qPrintable(QString::number(sent)));
        // The counter does count: a vector allocates.
        std::vector<int>* probe = new std::vector<int>(10);
        QVERIFY(gAllocations.load() - before >= 2);
        delete probe;
    }

    void noAllocationAfterTheGraspIsTaken() {
        TeleopLoop loop(boxGraspSpec(), boxLoad());
        loop.onConnected({10.f, 10.f, 10.f});
        loop.onApproach();
        const Telemetry settled = stoppedShort(loop);
        QVERIFY(!loop.onSettled(settled).isEmpty());  // allowed to allocate: once per approach
        QVERIFY(loop.takenAtMeasuredTips());
        FrameDecoder decoder;
        Command c;
        int sent = 0;
        turnStep(loop, settled.tipsM, 0, decoder, c);  // warm-up outside the count
        const long before = gAllocations.load();
        for (int i = 1; i <= 1000; ++i)
            sent += turnStep(loop, settled.tipsM, i, decoder, c) ? 1 : 0;
        // Drive mode too, the dragged pose set every frame as the viewport does.
        loop.setMode(TeleopMode::Drive);
        for (int i = 1001; i <= 2000; ++i) {
            loop.setDrivenDisplacement(
                Eigen::Isometry3d(Eigen::Translation3d(0, 0, 1e-5 * (i - 1000))));
            sent += turnStep(loop, settled.tipsM, i, decoder, c) ? 1 : 0;
        }
        QCOMPARE(gAllocations.load() - before, 0L);
        // Rigid about the taken grasp: sent. (Against the plan every step is slip.)
        QVERIFY2(sent > 1900, qPrintable(QString::number(sent)));
    }

    void graspTakenWhereTheFingertipsSettled() {
        TeleopLoop loop(boxGraspSpec(), boxLoad());
        const Floats9 planned = loop.approachTargets();
        const Telemetry t = stoppedShort(loop);
        Command c;
        // The defect: measured against the plan, 1.5 mm exceeds the slip tolerance (0.51 mm).
        QCOMPARE(loop.compute(t, c).reason, Withheld::Infeasible);
        QVERIFY(loop.solution().slip);
        QVERIFY(loop.tracker().slipToleranceMetres() < 0.0015 / 2);
        const QString said = loop.onSettled(t);
        QVERIFY2(said.contains("grasp taken at the measured fingertips (largest offset from the "
                               "plan: finger 1, 1.5 mm)"),
                 qPrintable(said));
        QVERIFY(loop.takenAtMeasuredTips());
        const trigrasp::grasp::Triple measured = toTriple(t.tipsM);
        for (int j = 0; j < 3; ++j) {
            QVERIFY(loop.tracker().tipsInitial()[j] == measured[j]);
            // The plan's normals and friction, not the positions.
            QVERIFY(loop.tracker().spec().contacts[j].normalInward ==
                    loop.planned().spec().contacts[j].normalInward);
        }
        QCOMPARE(loop.tracker().spec().friction.mu0, loop.planned().spec().friction.mu0);
        QVERIFY(loop.tracker().initial().feasible);
        // The initial grasping force solved for the measured positions.
        QVERIFY((loop.tracker().initial().lambda - loop.planned().initial().lambda).norm() > 1e-6);
        QCOMPARE(loop.approachTargets(), planned);  // every approach aims at the plan
        QCOMPARE(loop.compute(t, c).reason, Withheld::None);
        QVERIFY(!loop.solution().slip);
        QVERIFY(loop.solution().rigidityResidual < 1e-12);
        // A new approach: the plan again, until the next settle.
        loop.onApproach();
        QVERIFY(!loop.takenAtMeasuredTips());
        for (int j = 0; j < 3; ++j)
            QVERIFY(loop.tracker().tipsInitial()[j] == loop.planned().tipsInitial()[j]);
        QCOMPARE(loop.compute(t, c).reason, Withheld::Infeasible);
        QCOMPARE(loop.approachTargets(), planned);
    }

    void drivenTargetsMoveTheTakenGrasp() {
        TeleopLoop loop(boxGraspSpec(), boxLoad());
        loop.setMode(TeleopMode::Drive);
        const Eigen::Isometry3d lift(Eigen::Translation3d(0, 0, 0.01));
        loop.setDrivenDisplacement(lift);  // set before the grasp is taken, kept after
        const Floats9 planned = loop.approachTargets();
        Command c;
        Telemetry atPlan;
        atPlan.tipsM = planned;
        loop.compute(atPlan, c);
        for (int i = 0; i < 9; ++i) QCOMPARE(c.tipsM[i], planned[i] + (i % 3 == 2 ? 0.01f : 0.0f));
        const Telemetry t = stoppedShort(loop);
        loop.onSettled(t);
        loop.compute(t, c);
        trigrasp::grasp::Triple moved = toTriple(t.tipsM);
        for (auto& p : moved) p = lift * p;
        QCOMPARE(c.tipsM, toFloats(moved));
        QCOMPARE(c.tipsM[0], t.tipsM[0]);  // finger 1 is not sent back to its planned x
        loop.onApproach();
        loop.compute(atPlan, c);
        QCOMPARE(c.tipsM[0], planned[0]);
    }

    void aGraspThatCannotBeTakenIsWithheld_data() {
        QTest::addColumn<Floats9>("tips");
        QTest::addColumn<QString>("reason");
        // On one line: the grasp model refuses the spec (grasp::InputError).
        QTest::newRow("collinear") << Floats9{0.03f, 0, 0.05f, 0.0f, 0, 0.05f, -0.03f, 0, 0.05f}
                                   << "contacts: expected three non-collinear, distinct points";
        // Finger 1 5 cm above the others: the internal forces lie in the plane
        // of the three tips, which is then 48.6 degrees off finger 1's normal
        // (-x), wider than its cone (atan(0.9^2 * 0.8) = 33 degrees): the spec
        // is valid, its initial grasp infeasible.
        QTest::newRow("infeasible")
            << Floats9{0.03f, 0, 0.10f, -0.014434f, 0.025f, 0.05f, -0.014434f, -0.025f, 0.05f}
            << "finger 1: its cone axis leaves the contact plane";
    }

    void aGraspThatCannotBeTakenIsWithheld() {
        QFETCH(Floats9, tips);
        QFETCH(QString, reason);
        TeleopLoop loop(boxGraspSpec(), boxLoad());
        Telemetry t;
        t.tipsM = tips;
        QVERIFY(loop.onSettled(t).isEmpty());  // nothing taken: the withheld verdict says why
        QVERIFY(!loop.takenAtMeasuredTips() || !loop.tracker().initial().feasible);
        Command c;
        const Verdict v = loop.compute(t, c);
        QCOMPARE(v.reason, Withheld::Infeasible);
        QCOMPARE(v.code, TeleopLoop::kNoGraspAtTips);
        const QString text = loop.explain(v);
        QVERIFY2(text.startsWith("the initial grasp is not feasible at the measured fingertips: "),
                 qPrintable(text));
        QVERIFY2(text.size() > 64 && text.contains(reason),
                 qPrintable(text));  // with the model's reason
        // The next approach and settle where the fingertips belong: sent again.
        loop.onApproach();
        const Telemetry good = stoppedShort(loop);
        QVERIFY(!loop.onSettled(good).isEmpty());
        QCOMPARE(loop.compute(good, c).reason, Withheld::None);
    }

    // Follow mode sends the grasp where the fingertips put it, not each
    // reading: a finger's sensor noise is not fed back to its servo (the
    // fingers random-walked apart into slip), while the grasp follows the
    // object's motion.
    void followTargetsKeepTheGraspRigid() {
        TeleopLoop loop(boxGraspSpec(), boxLoad());
        loop.onConnected({10.f, 10.f, 10.f});
        const trigrasp::grasp::Triple tips0 = toTriple(loop.approachTargets());
        const Eigen::Isometry3d motion = Eigen::Translation3d(0.0, 0.0, 0.001) *
                                         Eigen::AngleAxisd(0.05, trigrasp::grasp::Vec3::UnitZ());
        trigrasp::grasp::Triple moved;
        for (int j = 0; j < 3; ++j) moved[j] = motion * tips0[j];
        Telemetry t;
        t.tipsM = toFloats(moved);
        Command c;
        loop.compute(t, c);
        // Without noise the targets are the moved grasp (float positions: 1e-8 m).
        for (int j = 0; j < 3; ++j) QVERIFY((toTriple(c.tipsM)[j] - moved[j]).norm() < 1e-7);
        // Finger 1 reads 0.2 mm off along x.
        t.tipsM[0] += 2e-4f;
        loop.compute(t, c);
        const trigrasp::grasp::Triple sent = toTriple(c.tipsM), read = toTriple(t.tipsM);
        for (int a = 0; a < 3; ++a)
            for (int b = a + 1; b < 3; ++b) {
                // The grasp's own distances (to float rounding), not the reading's.
                const double d0 = (tips0[a] - tips0[b]).norm();
                QVERIFY2(std::abs((sent[a] - sent[b]).norm() - d0) < 1e-7,
                         qPrintable(QString("fingers %1-%2: %3 m off")
                                        .arg(a + 1)
                                        .arg(b + 1)
                                        .arg((sent[a] - sent[b]).norm() - d0)));
            }
        // The grasp still follows the object: the sent centroid is the read one.
        QVERIFY(((sent[0] + sent[1] + sent[2]) - (read[0] + read[1] + read[2])).norm() / 3 < 1e-7);
        QVERIFY((sent[0] - read[0]).norm() > 1e-4);  // finger 1 is not sent to its reading
    }

    void overLimitIsWithheldNotScaled() {
        TeleopLoop loop(boxGraspSpec(), boxLoad());
        loop.onConnected({10.f, 10.f, 10.f});
        Telemetry t;
        t.tipsM = loop.approachTargets();
        Command c;
        QCOMPARE(loop.compute(t, c).reason, Withheld::None);
        const Floats9 feasible = c.forcesN;
        double largest = 0;
        for (int f = 0; f < 3; ++f) largest = std::max(largest, forceMagnitudeN(feasible, f));
        // A hand whose limit is just below the largest force: withheld, forces untouched.
        TeleopLoop tight(boxGraspSpec(), boxLoad());
        tight.onConnected({float(largest * 0.999), float(largest * 0.999), float(largest * 0.999)});
        Command c2;
        const Verdict v = tight.compute(t, c2);
        QCOMPARE(v.reason, Withheld::OverLimit);
        QVERIFY(v.finger >= 1 && v.finger <= 3);
        QVERIFY(v.valueN > v.limitN);
        QVERIFY(c2.forcesN == feasible);  // computed as is, never scaled to fit
        QVERIFY(tight.explain(v).contains(QString("finger %1").arg(v.finger)));
    }
};

QTEST_APPLESS_MAIN(TestTeleopAlloc)
#include "tst_hw_teleop_alloc.moc"
