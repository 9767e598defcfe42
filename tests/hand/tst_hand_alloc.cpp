// The hand's per-frame path allocates nothing: trackHand (three IKs
// warm-started from the last frame, Jacobians, torques) and evaluateHand,
// with reachable and unreachable targets, counted by a replaced global
// operator new around the calls.
#include <QtTest>

#include "../support/AllocationCounter.h"
#include "HandTestUtil.h"
#include "hand/HandFrame.h"

using namespace trigrasp::hand;
using namespace trigrasp::hand::test;

class TestHandAlloc : public QObject {
    Q_OBJECT
private slots:
    void frameDoesNotAllocate() {
        std::uniform_real_distribution<double> u(-1, 1);
        std::mt19937 g(41);
        const RandomHand h = randomHand(g, 4, true);
        const HandModel m = modelOf(h);
        const Eigen::Isometry3d base = randomPose(g);
        std::vector<Points> targets;
        std::vector<Forces> forces;
        for (int i = 0; i < 100; ++i) {
            const JointVector q = randomQ(m, g);
            Points p;
            for (int f = 0; f < 3; ++f)
                p[f] = m.tipCentre(f, q, base) +
                       (i % 5 == 0 ? 0.2 : 1e-4) * Eigen::Vector3d(u(g), u(g), u(g));
            targets.push_back(p);
            forces.push_back({Eigen::Vector3d(u(g), u(g), u(g)), Eigen::Vector3d(u(g), u(g), u(g)),
                              Eigen::Vector3d(u(g), u(g), u(g))});
        }
        HandFrame frame(m);
        Eigen::Vector3d tip;
        FingerJacobian j;
        const long before = trigrasp::test::allocations.load();
        for (int i = 0; i < 100; ++i) {
            trackHand(m, base, targets[i], forces[i], frame);
            evaluateHand(m, base, forces[i], frame);
            m.tipJacobian(i % 3, frame.q, base, tip, j);
        }
        QCOMPARE(trigrasp::test::allocations.load() - before, 0L);
        int unreached = 0;
        for (const FingerFrame& f : frame.fingers) unreached += f.reached ? 0 : 1;
        QVERIFY(frame.torque.allFinite());
        std::vector<int> probe;  // the counter works
        probe.push_back(unreached);
        QVERIFY(trigrasp::test::allocations.load() - before > 0);
    }
};

QTEST_APPLESS_MAIN(TestHandAlloc)
#include "tst_hand_alloc.moc"
