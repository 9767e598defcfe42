// Finger IK on random hands: reachable targets are reached to 1e-9 m inside
// the limits; for unreachable ones the distance reported is the nearest
// reachable point's within 1 %, against a dense grid search of the joint
// space written here (coarse grid, then zoomed grids around the best cells).
#include <QtTest>
#include <random>

#include "HandTestUtil.h"
#include "hand/HandIk.h"

using namespace trigrasp::hand;
using namespace trigrasp::hand::test;

namespace {

bool withinLimits(const HandModel& m, const JointVector& q) {
    for (int i = 0; i < m.dof(); ++i)
        if (q[i] < m.lowerLimits()[i] || q[i] > m.upperLimits()[i]) return false;
    return true;
}

/// Nearest distance from the finger's tip centre to the target over its
/// joints' box: a grid of `cells` per joint, then `zooms` finer grids
/// around each of the best few points.
double gridNearest(const HandModel& m, int finger, const Eigen::Vector3d& target, JointVector q) {
    const std::vector<int>& own = m.fingerJoints(finger);
    const int n = int(own.size());
    std::vector<double> a(n), b(n);
    for (int i = 0; i < n; ++i) a[i] = sampleLower(m, own[i]), b[i] = sampleUpper(m, own[i]);
    auto search = [&](const std::vector<double>& from, const std::vector<double>& to, int cells,
                      std::vector<std::pair<double, std::vector<double>>>& best, std::size_t keep) {
        std::vector<int> idx(n, 0);
        std::vector<double> x(n);
        while (true) {
            for (int i = 0; i < n; ++i) {
                x[i] = from[i] + (to[i] - from[i]) * idx[i] / double(cells);
                q[own[i]] = x[i];
            }
            const double d =
                (m.tipCentre(finger, q, Eigen::Isometry3d::Identity()) - target).norm();
            if (best.size() < keep || d < best.back().first) {
                best.emplace_back(d, x);
                std::sort(best.begin(), best.end(),
                          [](auto& l, auto& r) { return l.first < r.first; });
                if (best.size() > keep) best.pop_back();
            }
            int k = 0;
            while (k < n && ++idx[k] > cells) idx[k++] = 0;
            if (k == n) break;
        }
    };
    std::vector<std::pair<double, std::vector<double>>> best;
    search(a, b, 48, best, 6);
    std::vector<double> width(n);
    for (int i = 0; i < n; ++i) width[i] = (b[i] - a[i]) / 48;
    for (int zoom = 0; zoom < 6; ++zoom) {
        std::vector<std::pair<double, std::vector<double>>> next;
        for (const auto& [d, x] : best) {
            std::vector<double> from(n), to(n);
            for (int i = 0; i < n; ++i) {
                from[i] = std::max(a[i], x[i] - width[i]);
                to[i] = std::min(b[i], x[i] + width[i]);
            }
            search(from, to, 10, next, 6);
        }
        best = next;
        for (double& w : width) w /= 5;
    }
    return best.front().first;
}

/// IK to reachable targets on 400 random hands (every other one on a random
/// base), REPEATS per finger: the finger's own joints anywhere in their
/// limits, each at one of its limits with probability AT_LIMIT, the others (a
/// shared wrist) where the IK holds them. Checks each result; counts the
/// targets reached to 1e-9 m.
void reachRandomTargets(unsigned seed, int repeats, double atLimit, int& cases, int& reached) {
    std::mt19937 g(seed);
    std::bernoulli_distribution toLimit(atLimit), upper(0.5);
    for (int trial = 0; trial < 400; ++trial) {
        const RandomHand h = randomHand(g, 4, trial % 4 == 0);
        const HandModel m = modelOf(h);
        const Eigen::Isometry3d base = trial % 2 ? randomPose(g) : Eigen::Isometry3d::Identity();
        for (int k = 0; k < repeats; ++k)
            for (int f = 0; f < 3; ++f) {
                JointVector q = m.neutralPose(), truth = q;
                const JointVector any = randomQ(m, g);
                for (int i : m.fingerJoints(f)) {
                    truth[i] = any[i];
                    if (atLimit > 0 && toLimit(g) && std::isfinite(m.lowerLimits()[i]))
                        truth[i] = upper(g) ? m.upperLimits()[i] : m.lowerLimits()[i];
                }
                const Eigen::Vector3d target = m.tipCentre(f, truth, base);
                const IkResult r = reachFinger(m, f, target, base, q);
                ++cases;
                const double d = (m.tipCentre(f, q, base) - target).norm();
                QVERIFY(withinLimits(m, q));
                QVERIFY2(std::abs(d - r.distance) <= 1e-12,
                         qPrintable(QString("%1 vs %2").arg(d).arg(r.distance)));
                QCOMPARE(r.reached, r.distance <= 1e-9);
                if (r.reached) ++reached;
            }
    }
}

}  // namespace

class TestHandIk : public QObject {
    Q_OBJECT
private slots:
    void reachableTargetsAreReached() {
        int cases = 0, reached = 0;
        reachRandomTargets(21, 3, 0.0, cases, reached);
        if (QTest::currentTestFailed()) return;
        qInfo("reached %d of %d reachable targets", reached, cases);
        QVERIFY(reached >= 0.999 * cases);
    }

    /// Targets on the edge of the workspace: each of the finger's joints at
    /// one of its limits with probability 1/2 (the tip on a boundary of what
    /// it reaches, where the IK's joints are held at their limits).
    void targetsOnTheWorkspaceEdgeAreReached() {
        int cases = 0, reached = 0;
        reachRandomTargets(24, 1, 0.5, cases, reached);
        if (QTest::currentTestFailed()) return;
        qInfo("reached %d of %d targets on the workspace edge", reached, cases);
        QVERIFY(reached >= 0.999 * cases);
    }

    void unreachableTargetsGiveTheNearestDistance() {
        std::mt19937 g(22);
        std::uniform_real_distribution<double> u(-1, 1);
        int cases = 0;
        double worst = 0;
        while (cases < 60) {
            const RandomHand h = randomHand(g, 3, false);
            const HandModel m = modelOf(h);
            for (int f = 0; f < 3 && cases < 60; ++f) {
                const Eigen::Vector3d target =
                    m.tipCentre(f, randomQ(m, g), Eigen::Isometry3d::Identity()) +
                    0.04 * Eigen::Vector3d(u(g), u(g), u(g));
                JointVector q = m.neutralPose();
                const IkResult r = reachFinger(m, f, target, Eigen::Isometry3d::Identity(), q);
                const double nearest = gridNearest(m, f, target, m.neutralPose());
                if (nearest < 1e-3) continue;  // reachable after all, or nearly
                ++cases;
                QVERIFY(!r.reached);
                QVERIFY(withinLimits(m, q));
                const double rel = (r.distance - nearest) / nearest;
                worst = std::max(worst, rel);
                QVERIFY2(std::abs(rel) <= 0.01, qPrintable(QString("case %1: ik %2, grid %3")
                                                               .arg(cases)
                                                               .arg(r.distance)
                                                               .arg(nearest)));
            }
        }
        qInfo("largest excess over the grid's nearest: %.3g", worst);
    }

    void warmStartFollowsASmallMotion() {
        std::mt19937 g(23);
        const RandomHand h = randomHand(g, 3, false, true);
        const HandModel m = modelOf(h);
        JointVector q = randomQ(m, g);
        const JointVector truth = q;
        JointVector moved = truth;
        moved[m.fingerJoints(0)[0]] += 1e-3;
        const Eigen::Vector3d target = m.tipCentre(0, moved, Eigen::Isometry3d::Identity());
        const IkResult r = reachFinger(m, 0, target, Eigen::Isometry3d::Identity(), q);
        if (withinLimits(m, moved)) {
            QVERIFY(r.reached);
            QVERIFY(r.iterations <= 10);  // a few Gauss-Newton steps, no restarts
        }
        // the other fingers' joints are untouched
        for (int i : m.fingerJoints(1)) QCOMPARE(q[i], truth[i]);
    }
};

QTEST_APPLESS_MAIN(TestHandIk)
#include "tst_hand_ik.moc"
