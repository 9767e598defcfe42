// The paper's measure and the holding margin (core/quality/HoldingMeasure):
// per unit weight, the same k and forces as the tracker at rest, and the
// margin against a scan over the squeeze; the robust summaries' statistics.
#include <QtTest>
#include <cmath>

#include "QualityTestUtil.h"
#include "grasp/GraspTracker.h"
#include "quality/HoldingMeasure.h"
#include "quality/RobustQuality.h"

using namespace trigrasp;
using namespace trigrasp::quality;

namespace {

// Three fingers 120 degrees apart around a vertical can, pressing inwards:
// the weight is carried by friction.
grasp::GraspSpec canSpec() {
    grasp::GraspSpec s;
    for (int i = 0; i < 3; ++i) {
        const double a = 2.0 * M_PI * i / 3;
        const Vec3 p(0.04 * std::cos(a), 0.04 * std::sin(a), 0.05);
        s.contacts[i] = {p, Vec3(-p.x(), -p.y(), 0).normalized()};
    }
    s.friction = {0.6, 0.9};
    return s;
}

const Vec3 kGravity(0, 0, -9.81), kCom(0, 0, 0.05);

}  // namespace

class TestQualityHolding : public QObject {
    Q_OBJECT

private slots:
    // Per unit weight: the tracker's k for a weight of W newtons is W times it.
    void paperMeasureScalesWithTheWeight() {
        const HoldingQuality q = holdingQuality(canSpec(), kCom, kGravity, 2.0);
        QVERIFY(q.feasible);
        QVERIFY(q.kPerWeight > 0.0);
        const grasp::GraspTracker t(canSpec());
        grasp::Wrench w;
        const double weight = 7.5;
        w.head<3>() = -weight * kGravity.normalized();
        w.tail<3>() = -kCom.cross(weight * kGravity.normalized());
        grasp::ForceSolution s;
        t.update(t.tipsInitial(), w, s);
        QVERIFY(s.feasible);
        QVERIFY(std::abs(s.k / weight - q.kPerWeight) <= 1e-12 * q.kPerWeight);
        double largest = 0.0;
        for (const auto& f : s.finalForce) largest = std::max(largest, f.norm());
        QVERIFY(std::abs(largest / weight - q.maxForcePerWeight) <= 1e-12 * largest / weight);
        QVERIFY(!q.margin);  // no force limits, no margin
    }

    // The margin is the best over every squeeze k >= k*; a scan of 20 000
    // values of k never does better and comes within 1e-4 (the scan's step).
    void marginIsTheBestSqueeze() {
        grasp::GraspSpec s = canSpec();
        s.maxForceNewton = std::array<double, 3>{10.0, 12.0, 8.0};
        const double weight = 3.0;
        const HoldingQuality q = holdingQuality(s, kCom, kGravity, weight);
        QVERIFY(q.feasible);
        QVERIFY(q.margin.has_value());
        grasp::GraspSpec cones = s;
        cones.maxForceNewton.reset();
        const grasp::GraspTracker t(cones);
        grasp::Wrench w;
        w.head<3>() = -kGravity.normalized();
        w.tail<3>() = -kCom.cross(kGravity.normalized());
        grasp::ForceSolution sol;
        t.update(t.tipsInitial(), w, sol);
        double best = 0.0;
        for (int i = 0; i <= 20000; ++i) {
            const double k = sol.k + i * 1e-3 * sol.k;
            double held = std::numeric_limits<double>::infinity();
            for (int j = 0; j < 3; ++j)
                held =
                    std::min(held, (*s.maxForceNewton)[j] /
                                       (sol.manipulationForce[j] + k * sol.graspForce[j]).norm());
            best = std::max(best, held / weight);
        }
        QVERIFY2(best <= *q.margin * (1 + 1e-12), qPrintable(QString::number(best - *q.margin)));
        QVERIFY2(best >= *q.margin * (1 - 1e-4), qPrintable(QString::number(best - *q.margin)));
        // A heavier object is held with a smaller margin, in proportion.
        const HoldingQuality heavier = holdingQuality(s, kCom, kGravity, 2 * weight);
        QVERIFY(std::abs(*heavier.margin * 2 - *q.margin) <= 1e-12 * *q.margin);
    }

    void collinearContactsAreNotFeasible() {
        grasp::GraspSpec s = canSpec();
        s.contacts[2].position = 0.5 * (s.contacts[0].position + s.contacts[1].position);
        QVERIFY(!holdingQuality(s, kCom, kGravity, 1.0).feasible);
    }

    void quantileInterpolates() {
        std::vector<double> v{5, 1, 4, 2, 3};
        QCOMPARE(quantile(v, 0.0), 1.0);
        QCOMPARE(quantile(v, 0.5), 3.0);
        QCOMPARE(quantile(v, 0.05), 1.2);  // (n-1) q = 0.2 between 1 and 2
    }

    // With no spread the robust summary is the measure itself; with a
    // spread it is seeded (the same twice) and brackets the nominal value.
    void robustSummaries() {
        WrenchGrasp g;
        g.mu = 0.5;
        for (int i = 0; i < 3; ++i) {
            const double a = 2.0 * M_PI * i / 3;
            const Vec3 p(std::cos(a), std::sin(a), 0);
            g.contacts[i] = {p, -p};
        }
        WrenchSpace space;
        const double nominal = space.evaluate(g).epsilonL1;
        RobustOptions o;
        o.samples = 20;
        const RobustResult same = robustQuality(g, Measure::EpsilonL1, o);
        QCOMPARE(same.forceClosureProbability, 1.0);
        QVERIFY(std::abs(same.mean - nominal) <= 1e-12 * nominal);
        o.dmu = 0.2;
        o.dpos = 0.1;
        o.seed = 7;
        const RobustResult a = robustQuality(g, Measure::EpsilonL1, o);
        const RobustResult b = robustQuality(g, Measure::EpsilonL1, o);
        QCOMPARE(a.mean, b.mean);
        QCOMPARE(a.quantile05, b.quantile05);
        QVERIFY(a.quantile05 < a.mean);
        QVERIFY(a.quantile05 < nominal);
        o.dmu = 0.5;  // not below mu
        QVERIFY_THROWS_EXCEPTION(grasp::InputError, robustQuality(g, Measure::EpsilonL1, o));
    }
};

QTEST_APPLESS_MAIN(TestQualityHolding)
#include "tst_quality_holding.moc"
