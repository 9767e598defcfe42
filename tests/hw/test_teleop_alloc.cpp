// The per-frame teleoperation path allocates nothing: TELEMETRY bytes in,
// decoder, GraspTracker, limit check, COMMAND bytes out. Counted by
// replacing the global operator new in this test binary.
#include "BoxGrasp.h"

#include "hw/codec/ForceLimit.h"
#include "hw/codec/FrameDecoder.h"
#include "hw/teleop/TeleopLoop.h"

#include "../support/AllocationCounter.h"

#include <QTest>
#include <atomic>
#include <cmath>
#include <cstdlib>
#include <new>

namespace {
std::atomic<long>& gAllocations = trigrasp::test::allocations;
}

using namespace trigrasp::hw;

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
                t.tipsM[3 * f + 1] = float(std::sin(a) * tips0[3 * f] + std::cos(a) * tips0[3 * f + 1]);
            }
            const std::size_t n = encodeFrame(makeTelemetry(t), static_cast<std::uint16_t>(i), wire);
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
#include "test_teleop_alloc.moc"
