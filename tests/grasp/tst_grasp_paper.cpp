// The paper's own variants (kept for comparison) and where each differs from
// the exact method; the full optimum against the closed form.
#include <QtTest>
#include <algorithm>

#include "GraspTestUtil.h"
#include "grasp/FullOptimum.h"
#include "grasp/GraspModel.h"
#include "grasp/PaperVariants.h"

using namespace trigrasp::grasp;
using namespace trigrasp::grasp::test;

namespace {

double mu(const GraspTracker& t) { return t.spec().friction.safetyFactor * t.spec().friction.mu0; }

/// n random grasps, each moved by a random rotation under a random wrench,
/// and the full optimum of the step started from the closed form:
/// check(tracker, tips, step, optimum) for each (the optimum converged).
template <class F>
void forEachReferenceOptimum(std::mt19937& g, int n, F&& check) {
    for (int i = 0; i < n; ++i) {
        const GraspTracker t(feasibleGrasp(g));
        const Triple tips = moved(t.tipsInitial(), randomRotation(g), Vec3::Zero());
        ForceSolution s;
        t.update(tips, randomWrench(g), s);
        const FullOptimumResult r =
            fullOptimum(tips, s.manipulationForce, s.normals, mu(t), s.k * t.initial().lambda);
        QVERIFY(r.converged);
        check(t, tips, s, r);
        if (QTest::currentTestFailed()) return;
    }
}

}  // namespace

class TestGraspPaper : public QObject {
    Q_OBJECT
private slots:
    void reducedSchemeIsInEquilibriumButCarriesInternalForce() {
        std::mt19937 g(21);
        std::vector<double> rel;
        for (int i = 0; i < 200; ++i) {
            const GraspTracker t(feasibleGrasp(g));
            const Triple tips = moved(t.tipsInitial(), randomRotation(g), Vec3::Zero());
            const Wrench w = randomWrench(g);
            ForceSolution s;
            t.update(tips, w, s);
            Triple fp;
            paperReducedManipulationT<double>(tips, w.head<3>(), w.tail<3>(), fp);
            Vec3 f = Vec3::Zero(), m = Vec3::Zero();
            double diff = 0, size = 0;
            for (int j = 0; j < 3; ++j) {
                f += fp[j];
                m += tips[j].cross(fp[j]);
                diff += (fp[j] - s.manipulationForce[j]).squaredNorm();
                size += s.manipulationForce[j].squaredNorm();
            }
            QVERIFY((f - w.head<3>()).norm() < 1e-10 * (1 + w.norm()));  // equilibrium holds
            QVERIFY((m - w.tail<3>()).norm() < 1e-10 * (1 + w.norm()));
            rel.push_back(std::sqrt(diff / size));
        }
        std::sort(rel.begin(), rel.end());
        // the reference measured a 21 % median (docs/algorithm.md): anything above 1 % is a real
        // difference
        QVERIFY2(rel[rel.size() / 2] > 0.01, qPrintable(QString::number(rel[rel.size() / 2])));
    }

    void literalKRuleLeavesAPullingFingerOutsideTheCone() {
        std::mt19937 g(22);
        int differs = 0;
        for (int i = 0; i < 2000; ++i) {
            const GraspTracker t(feasibleGrasp(g));
            const Triple tips = moved(t.tipsInitial(), randomRotation(g), Vec3::Zero());
            ForceSolution s;
            t.update(tips, randomWrench(g), s);
            const PaperK pk = paperLiteralK(s.manipulationForce, s.graspForce, s.normals, mu(t));
            if (std::abs(pk.k - s.k) <= 1e-9 * (1 + s.k)) continue;
            ++differs;
            QVERIFY(pk.k < s.k);  // the literal rule only ever under-squeezes
            double worst = 1e300;
            for (int j = 0; j < 3; ++j) {
                const Vec3 f = s.manipulationForce[j] + pk.k * s.graspForce[j];
                const double fn = f.dot(s.normals[j]);
                worst = std::min(worst, mu(t) * fn - (f - fn * s.normals[j]).norm());
            }
            QVERIFY(worst < 0);  // some final force leaves its safety cone
        }
        qInfo("literal k differs in %d of 2000", differs);
        QVERIFY(differs > 5);
    }

    void screwFormulasFailAtHalfTurnsAndSmallScales() {
        std::mt19937 g(23);
        const GraspTracker t(randomGrasp(g));
        const Triple& t0 = t.tipsInitial();
        const Vec3 inPlane =
            ((t0[2] - t0[1]).normalized() + 0.3 * (t0[0] - t0[1]).normalized()).normalized();
        const Mat3 half = rotation(inPlane + Vec3(0, 0, 0).cross(inPlane), M_PI);
        const Triple now = moved(t0, half, Vec3::Zero());
        const Displacement paper = paperScrewDisplacement(t0, now);
        ForceSolution s;
        t.update(now, Wrench::Zero(), s);
        QVERIFY((s.displacement.rotation - half).cwiseAbs().maxCoeff() < 1e-12);
        const Mat3 general = rotation(Vec3(0.2, 0.3, 0.9), M_PI);
        const Triple now2 = moved(t0, general, Vec3::Zero());
        const double errGeneral =
            (paperScrewDisplacement(t0, now2).rotation - general).cwiseAbs().maxCoeff();
        t.update(now2, Wrench::Zero(), s);
        QVERIFY((s.displacement.rotation - general).cwiseAbs().maxCoeff() < 1e-12);
        // at a half turn the paper either divides by ~0 or takes the wrong case: one of the two
        // fails
        const double errPlane = (paper.rotation - half).cwiseAbs().maxCoeff();
        QVERIFY2(std::max(errPlane, errGeneral) > 1e-3,
                 qPrintable(QString("%1 %2").arg(errPlane).arg(errGeneral)));
        // millimetre grasp, small general rotation: the absolute epsilon misreads it as in-plane
        const GraspTracker mm(randomGrasp(g, 0.001));
        const Mat3 small = rotation(Vec3(0.1, 0.2, 1.0), 2e-5);
        const Triple mmNow = moved(mm.tipsInitial(), small, Vec3::Zero());
        const Displacement pmm = paperScrewDisplacement(mm.tipsInitial(), mmNow);
        mm.update(mmNow, Wrench::Zero(), s);
        QVERIFY((s.displacement.rotation - small).cwiseAbs().maxCoeff() < 1e-13);
        QVERIFY(pmm.kind != DisplacementCase::General);
        QVERIFY((pmm.rotation - small).cwiseAbs().maxCoeff() >
                1e-7);  // error of the order of the angle
    }

    void fullOptimumNeverSqueezesMoreThanTheClosedForm() {
        std::mt19937 g(24);
        int strictlyLess = 0;
        forEachReferenceOptimum(
            g, 50,
            [&](const GraspTracker& t, const Triple&, const ForceSolution& s,
                const FullOptimumResult& r) {
                QVERIFY(r.internalNorm <= r.startInternalNorm * (1 + 1e-9) + 1e-12);
                for (int j = 0; j < 3; ++j)
                    QVERIFY(inCone(r.finalForce[j], s.normals[j], mu(t), 1e-6));
                if (r.internalNorm < 0.99 * r.startInternalNorm) ++strictlyLess;
            });
        QVERIFY(strictlyLess > 5);  // the 3-D null space buys real savings
    }

    // An independent check that the reference is the optimum. The problem is
    // convex, so a point is optimal exactly when no feasible point near it
    // has a smaller |N lambda|. Around the returned lambda, no probe (600
    // random directions at each of three radii, 1e-2, 1e-4 and 1e-7 of |lambda|) is
    // both inside every safety cone and lower by more than 1e-9 relative.
    // That bound is round-off plus SLSQP's xtol_rel of 1e-10.
    void fullOptimumHasNoFeasibleDescent() {
        std::mt19937 g(26);
        std::normal_distribution<double> normal;
        int feasibleProbes = 0;
        forEachReferenceOptimum(
            g, 30,
            [&](const GraspTracker& t, const Triple& tips, const ForceSolution& s,
                const FullOptimumResult& r) {
                const NullBasis nb = nullBasis(tips);
                const double size = std::max(r.lambda.norm(), 1e-9);
                for (const double radius : {1e-2, 1e-4, 1e-7})
                    for (int p = 0; p < 600; ++p) {
                        Vec3 d(normal(g), normal(g), normal(g));
                        const Vec3 l = r.lambda + d * (radius * size / d.norm());
                        const Triple fi = internalForces(nb, l);
                        bool feasible = true;
                        for (int j = 0; j < 3; ++j)
                            feasible &= coneMargin(s.manipulationForce[j] + fi[j], s.normals[j],
                                                   mu(t)) >= 0;
                        if (!feasible) continue;
                        ++feasibleProbes;
                        QVERIFY2((nb * l).norm() >= r.internalNorm * (1 - 1e-9),
                                 qPrintable(QString("probe %1 below the optimum %2")
                                                .arg((nb * l).norm(), 0, 'g', 17)
                                                .arg(r.internalNorm, 0, 'g', 17)));
                    }
            });
        QVERIFY2(feasibleProbes > 4500,
                 qPrintable(QString::number(feasibleProbes)));  // the probes test something
    }

    // The start the benchmark times: the initial lambda direction scaled to the
    // largest manipulation force, which knows nothing of the closed form. The
    // problem is convex with a strictly convex objective (N has full column
    // rank), so SLSQP must reach the same optimum as from the closed form, to
    // 1e-8 of the force scale (xtol_rel is 1e-10 on lambda).
    void fullOptimumFromAStartWithoutTheClosedForm() {
        std::mt19937 g(25);
        for (int i = 0; i < 200; ++i) {
            const GraspTracker t(feasibleGrasp(g));
            const Triple tips = moved(t.tipsInitial(), randomRotation(g), Vec3::Zero());
            ForceSolution s;
            t.update(tips, randomWrench(g), s);
            double scale = 0;
            for (const Vec3& f : s.manipulationForce) scale = std::max(scale, f.norm());
            const FullOptimumResult fair = fullOptimum(tips, s.manipulationForce, s.normals, mu(t),
                                                       scale * t.initial().lambda);
            const FullOptimumResult ref =
                fullOptimum(tips, s.manipulationForce, s.normals, mu(t), s.k * t.initial().lambda);
            if (!(fair.converged && ref.converged))
                qInfo("grasp %d: fair %d (%d evals, %g) ref %d", i, fair.converged,
                      fair.evaluations, fair.internalNorm, ref.converged);
            QVERIFY(fair.converged && ref.converged);
            QVERIFY2(
                std::abs(fair.internalNorm - ref.internalNorm) <= 1e-8 * (ref.internalNorm + scale),
                qPrintable(QString("%1 vs %2").arg(fair.internalNorm).arg(ref.internalNorm)));
            QVERIFY(fair.internalNorm <=
                    ref.startInternalNorm * (1 + 1e-9) + 1e-9 * scale);  // never above k |Fg|
            for (int j = 0; j < 3; ++j)
                QVERIFY(inCone(fair.finalForce[j], s.normals[j], mu(t), 1e-6));
        }
    }
};

QTEST_APPLESS_MAIN(TestGraspPaper)
#include "tst_grasp_paper.moc"
