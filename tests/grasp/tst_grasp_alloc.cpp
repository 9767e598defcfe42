// GraspTracker::update allocates nothing: global operator new is replaced
// in this test binary and counted around the calls.
#include <QtTest>
#include <atomic>
#include <cstdlib>
#include <new>

#include "../support/AllocationCounter.h"
#include "GraspTestUtil.h"

namespace {
std::atomic<long>& gAllocations = trigrasp::test::allocations;
}

using namespace trigrasp::grasp;
using namespace trigrasp::grasp::test;

class TestGraspAlloc : public QObject {
    Q_OBJECT
private slots:
    void updateDoesNotAllocate() {
        std::mt19937 g(31);
        GraspSpec spec = randomGrasp(g);
        spec.maxForceNewton = std::array<double, 3>{8, 8, 8};
        const GraspTracker t(spec);
        std::vector<Triple> tips;
        std::vector<Wrench> wrenches;
        for (int i = 0; i < 200; ++i) {  // every displacement case and failure path
            const double angle = i % 4 == 0 ? M_PI : (i % 4 == 1 ? 0.0 : 0.7);
            tips.push_back(
                moved(t.tipsInitial(), rotation(Vec3(i % 3, 1, 2), angle), Vec3(0.01 * i, 0, 0)));
            if (i % 7 == 0) tips.back()[1].x() += 0.01;   // slip
            if (i % 11 == 0) tips.back()[2].y() += 1e-7;  // not rigid to round-off: the triad fit
            if (i % 13 == 0) tips.back()[2] = 0.5 * (tips.back()[0] + tips.back()[1]);  // collinear
            wrenches.push_back(randomWrench(g, i % 5 == 0 ? 100.0 : 5.0));
        }
        ForceSolution out;
        const long before = gAllocations.load();
        for (int i = 0; i < 200; ++i) t.update(tips[i], wrenches[i], out);
        QCOMPARE(gAllocations.load() - before, 0L);
        // the counter works: a vector growing does allocate
        std::vector<int> probe;
        probe.push_back(1);
        QVERIFY(gAllocations.load() - before > 0);
    }
};

QTEST_APPLESS_MAIN(TestGraspAlloc)
#include "tst_grasp_alloc.moc"
