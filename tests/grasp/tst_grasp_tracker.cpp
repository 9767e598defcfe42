// GraspTracker::update: properties on random grasps, the manipulation force
// against a dense pseudo-inverse, k and the force limits against a search.
// The displacement and the failing steps: tst_grasp_displacement.cpp.
#include <Eigen/QR>
#include <QtTest>

#include "GraspTestUtil.h"
#include "grasp/DiagnosticsT.h"
#include "grasp/FailureText.h"
#include "grasp/GraspModel.h"
#include "grasp/ManipulationForceT.h"

using namespace trigrasp::grasp;
using namespace trigrasp::grasp::test;

namespace {

bool allInCones(const GraspTracker& t, const ForceSolution& s, double k, double relTol) {
    const double mu = t.spec().friction.safetyFactor * t.spec().friction.mu0;
    for (int j = 0; j < 3; ++j) {
        const Vec3 f = s.manipulationForce[j] + k * s.graspForce[j];
        if (!inCone(f, s.normals[j], mu, relTol)) return false;
        if (t.spec().maxForceNewton && f.norm() > (*t.spec().maxForceNewton)[j] * (1 + relTol))
            return false;
    }
    return true;
}

/// Smallest feasible k by a grid scan and bisection, independent of the closed form.
double searchK(const GraspTracker& t, const ForceSolution& s, double kMax) {
    const int n = 20000;
    double prev = 0;
    for (int i = 0; i <= n; ++i) {
        const double k = kMax * i / n;
        if (!allInCones(t, s, k, 0)) {
            prev = k;
            continue;
        }
        if (i == 0) return 0;
        double lo = prev, hi = k;
        for (int it = 0; it < 200; ++it) {
            const double mid = 0.5 * (lo + hi);
            (allInCones(t, s, mid, 0) ? hi : lo) = mid;
        }
        return hi;
    }
    return -1;  // none found
}

}  // namespace

class TestGraspTracker : public QObject {
    Q_OBJECT
private slots:
    void randomGraspProperties() {
        std::mt19937 g(11);
        int withK = 0;
        for (int i = 0; i < 200; ++i) {
            const GraspTracker t(feasibleGrasp(g));
            const Triple tips = moved(t.tipsInitial(), randomRotation(g), Vec3(0.01, -0.02, 0.03));
            const Wrench w = randomWrench(g);
            ForceSolution s;
            t.update(tips, w, s);
            QVERIFY(s.feasible);
            Vec3 f = Vec3::Zero(), m = Vec3::Zero();
            for (int j = 0; j < 3; ++j) {
                f += s.finalForce[j];
                m += tips[j].cross(s.finalForce[j]);
            }
            const double scale = w.head<3>().norm() + w.tail<3>().norm() / 0.05 + s.k;
            // sums of ~10 terms of size scale: round-off well under 1e-13 scale
            QVERIFY((f - w.head<3>()).norm() <= 1e-13 * scale);
            QVERIFY((m - w.tail<3>()).norm() <= 1e-13 * scale * 0.3);
            for (int a = 0; a < 3; ++a) {  // no interaction component (eqs 18-20)
                const int b = (a + 1) % 3;
                const double inter =
                    (s.manipulationForce[a] - s.manipulationForce[b]).dot(tips[a] - tips[b]);
                QVERIFY(std::abs(inter) <= 1e-14 * scale);
            }
            QVERIFY(allInCones(t, s, s.k, 1e-12));  // boundary finger sits on the cone to round-off
            if (s.k > 0) {
                ++withK;
                QVERIFY(!allInCones(t, s, s.k * (1 - 1e-7), 0));  // and no smaller k works
                const double ks = searchK(t, s, 2 * s.k + 1);
                QVERIFY2(std::abs(ks - s.k) <= 1e-9 * (1 + s.k),
                         qPrintable(QString("%1 vs %2").arg(ks).arg(s.k)));
            } else {
                QCOMPARE(s.criticalFinger, 0);
            }
        }
        QVERIFY(withK > 50);
    }

    // A symmetric disc (equal contacts, normals to the centre) turned anywhere
    // and holding its weight along its axis: the three a_j are equal, and
    // finger 1 is critical ("the lowest index on a tie"). Their round-off
    // differs by a few ulps, which named finger 2 or 3 before in most turns.
    void symmetricGraspTiesGoToFingerOne() {
        std::mt19937 g(53);
        GraspSpec disc;
        for (int j = 0; j < 3; ++j) {
            const double a = 2 * M_PI * j / 3;
            const Vec3 p(std::cos(a), std::sin(a), 0);
            disc.contacts[j].position = 0.05 * p;
            disc.contacts[j].normalInward = -p;
        }
        const GraspTracker t(disc);
        QVERIFY(t.initial().feasible);
        int unordered = 0;  // turns where the raw a_j would name a later finger
        for (int i = 0; i < 100; ++i) {
            const Mat3 r = randomRotation(g);
            const Vec3 centre(0.01, 0.02, -0.03), f = r * Vec3(0, 0, 3.9);
            Wrench w;
            w << f, centre.cross(f);  // along the axis, through the centre
            ForceSolution s;
            t.update(moved(t.tipsInitial(), r, centre), w, s);
            QVERIFY(s.feasible && s.k > 0);
            const auto& a = s.kLowerBounds;
            const double spread = std::max({a[0], a[1], a[2]}) - std::min({a[0], a[1], a[2]});
            // equal to round-off (3.3e-14 of k at most, measured over these 100 turns)
            QVERIFY2(spread <= 1e-12 * s.k, qPrintable(QString::number(spread / s.k)));
            if (a[1] > a[0] || a[2] > a[0]) ++unordered;
            QCOMPARE(s.criticalFinger, 1);
        }
        QVERIFY2(unordered > 10, qPrintable(QString::number(unordered)));
        // Apart by more than the tie's 1e-9, the largest is critical: a
        // sideways push on finger 2's side.
        Wrench w = Wrench::Zero();
        w.head<3>() = Vec3(0, 0, 3.9) + 0.5 * t.tipsInitial()[1].normalized();
        ForceSolution s;
        t.update(t.tipsInitial(), w, s);
        const auto& a = s.kLowerBounds;
        const int largest = int(std::max_element(a.begin(), a.end()) - a.begin()) + 1;
        QVERIFY(largest != 1);
        QCOMPARE(s.criticalFinger, largest);
    }

    // A finger has an a_j exactly when its grasping force is strictly inside
    // its safety cone; tips pushed apart at random put some outside.
    void lowerBoundOnlyInsideTheCone() {
        std::mt19937 g(61);
        std::normal_distribution<double> nudge(0.0, 0.02);
        int without = 0, with = 0;
        for (int i = 0; i < 300; ++i) {
            const GraspTracker t(feasibleGrasp(g));
            Triple tips = moved(t.tipsInitial(), randomRotation(g), Vec3::Zero());
            for (Vec3& p : tips) p += Vec3(nudge(g), nudge(g), nudge(g));
            ForceSolution s;
            t.update(tips, randomWrench(g), s);
            if (s.failure == StepFailure::Degenerate) continue;
            const double m =
                1 + std::pow(t.spec().friction.mu0 * t.spec().friction.safetyFactor, 2);
            for (int j = 0; j < 3; ++j) {
                const double fgn = s.graspForce[j].dot(s.normals[j]);
                const bool inside = s.graspForce[j].squaredNorm() - m * fgn * fgn < 0 && fgn > 0;
                if (std::abs(s.graspForce[j].squaredNorm() - m * fgn * fgn) <
                    1e-9 * s.graspForce[j].squaredNorm())
                    continue;  // on the cone to round-off: either answer
                QCOMPARE(s.hasLowerBound[j], inside);
                (inside ? with : without) += 1;
                if (!inside) {
                    QCOMPARE(s.kLowerBounds[j], 0.0);
                    QVERIFY(!s.feasible && s.failure == StepFailure::NoFiniteK);
                }
            }
        }
        QVERIFY2(without > 20 && with > 20,
                 qPrintable(QString("%1 without, %2 with").arg(without).arg(with)));
    }

    // In a thin contact triangle (height h, longest edge L) the manipulation
    // force keeps eps L / h, as an SVD of W does: J' is inverted from the
    // plane's normal u x v, not by its adjugate, whose determinant cancelled
    // and lost eps (L/h)^2 (4.4e-6 relative at h/L = 3e-6). Against a long
    // double pseudo-inverse of W (eps 1e-19).
    void manipulationForceExactInThinTriangles() {
        std::mt19937 g(71);
        using LMat = Eigen::Matrix<long double, Eigen::Dynamic, Eigen::Dynamic>;
        double worst = 0;
        for (const double ratio : {1e-3, 1e-4, 1e-5, 3e-6, 1.5e-6}) {
            for (int i = 0; i < 20; ++i) {
                const double L = 0.1;
                std::uniform_real_distribution<double> along(0.1, 0.9);
                const Triple flat{Vec3(0, 0, 0), Vec3(along(g) * L, ratio * L, 0), Vec3(L, 0, 0)};
                const Triple tips = moved(flat, randomRotation(g), Vec3(0.2, -0.1, 0.3));
                const Wrench w = randomWrench(g);
                Tri<double> body{tips[2] - tips[1], tips[0] - tips[1], tips[0] - tips[2]};
                const double len2[3] = {body[0].squaredNorm(), body[1].squaredNorm(),
                                        body[2].squaredNorm()};
                Tri<double> fm;
                manipulationForceT<double>(tips, body, len2, w.head<3>(), w.tail<3>(), fm);
                const LMat W = graspMatrix(tips).cast<long double>();
                const Eigen::Matrix<long double, Eigen::Dynamic, 1> ref =
                    W.completeOrthogonalDecomposition().pseudoInverse() * w.cast<long double>();
                long double err = 0, size = 0;
                for (int j = 0; j < 3; ++j)
                    for (int c = 0; c < 3; ++c) {
                        err += std::pow(fm[j][c] - ref(3 * j + c), 2);
                        size += std::pow(ref(3 * j + c), 2);
                    }
                const double rel = double(std::sqrt(err / size));
                worst = std::max(worst, rel * ratio);
                // eps L/h: measured at most 2.0e-16 / ratio over these 100
                // triangles; 2e-15 / ratio leaves a factor 10
                QVERIFY2(rel <= 2e-15 / ratio,
                         qPrintable(QString("h/L = %1: %2").arg(ratio).arg(rel)));
            }
        }
        QVERIFY(worst > 0);  // the comparison sees round-off at all
    }

    void manipulationForceMatchesPseudoInverse() {
        std::mt19937 g(12);
        for (int i = 0; i < 100; ++i) {
            const GraspTracker t(feasibleGrasp(g));
            const Triple tips = moved(t.tipsInitial(), randomRotation(g), Vec3(0.2, 0.1, -0.3));
            const Wrench w = randomWrench(g);
            ForceSolution s;
            t.update(tips, w, s);
            const Eigen::MatrixXd W = graspMatrix(tips);
            const Eigen::VectorXd dense = W.completeOrthogonalDecomposition().pseudoInverse() * w;
            Eigen::VectorXd fast(9);
            fast << s.manipulationForce[0], s.manipulationForce[1], s.manipulationForce[2];
            // both solve a system with cond(W W^T) ~ (reach/edge)^2 ~ 1e2: 1e-12 is ~1e2 x 1e2 eps
            QVERIFY2((fast - dense).norm() <= 1e-12 * dense.norm(),
                     qPrintable(QString::number((fast - dense).norm())));
        }
    }

    void rotationsOfRandomRigidMotions() {
        std::mt19937 g(13);
        for (int i = 0; i < 500; ++i) {
            const GraspTracker t(randomGrasp(g));
            const Mat3 r = randomRotation(g);
            ForceSolution s;
            t.update(moved(t.tipsInitial(), r, Vec3(0.1, 0.2, 0.3)), Wrench::Zero(), s);
            // moved tips carry round-off ~eps |tip|; R loses at most ~1/delta = 1e3 of it
            QVERIFY2(rotationError(s.displacement.rotation, r) < 1e-12,
                     qPrintable(QString::number(i)));
            QVERIFY(!s.slip);
            const Eigen::AngleAxisd aa(r);
            QVERIFY(std::abs(s.displacement.angleRad - aa.angle()) < 1e-11);
        }
    }

    void marginsExactForNearlyNormalForces() {
        // A final force whose tangential part is 1e-9 of its normal part, in
        // pieces fm + k fg, at three scales and in a tilted frame: the margin
        // in newtons is mu fn - ft to round-off of the force (sqrt(|f|^2 -
        // fn^2) gives ft = 0 here, an error of 1e-9 |f|), the margin in
        // degrees atan(mu) - atan(ft / fn).
        FrameModelT<double> m;
        m.coneMu = 0.54;
        DisplacementT<double> d;  // a translation: no angle lane
        const Mat3 tilt = Eigen::AngleAxisd(0.7, Vec3(1, 2, 3).normalized()).toRotationMatrix();
        for (double scale : {1e-3, 1.0, 1e4}) {
            Triple fm, fg, n;
            const double tangential[3] = {1e-9, 3e-12, 0.0};
            for (int j = 0; j < 3; ++j) {
                n[j] = tilt * Vec3(0, 0, 1);
                fm[j] = tilt * Vec3(tangential[j] * scale + 0.25 * scale, 0, 0.5 * scale);
                fg[j] = tilt * Vec3(-0.125 * scale, 0, 0.25 * scale);
            }
            const double k = 2.0;  // ff_j = (tangential_j, 0, 1) * scale
            double mn[3], md[3];
            diagnosticsT(m, fm, fg, k, n, d, mn, md);
            for (int j = 0; j < 3; ++j) {
                const double ft = tangential[j] * scale, fn = scale;
                QVERIFY2(std::abs(mn[j] - (m.coneMu * fn - ft)) <= 4e-16 * scale,
                         qPrintable(QString("scale %1 finger %2: margin %3 N, exact %4")
                                        .arg(scale)
                                        .arg(j)
                                        .arg(mn[j], 0, 'g', 17)
                                        .arg(m.coneMu * fn - ft, 0, 'g', 17)));
                const double deg = (std::atan(m.coneMu) - std::atan(ft / fn)) * 180 / M_PI;
                QVERIFY2(std::abs(md[j] - deg) <= 1e-13,
                         qPrintable(QString("finger %1: %2 deg, exact %3")
                                        .arg(j)
                                        .arg(md[j], 0, 'g', 17)
                                        .arg(deg, 0, 'g', 17)));
            }
        }
    }

    void forceLimitsAgainstSearchIncludingHighFriction() {
        std::mt19937 g(16);
        std::uniform_real_distribution<double> lim(3, 30);
        int agreedFeasible = 0, agreedInfeasible = 0;
        for (int i = 0; i < 300; ++i) {
            GraspSpec spec = feasibleGrasp(g, 0.05, i % 2 ? 2.0 : 0.8);  // mu = sf mu0 > 1 on odd i
            const Wrench w = randomWrench(g);
            const Triple tips =
                moved(GraspTracker(spec).tipsInitial(), randomRotation(g, 1.0), Vec3::Zero());
            ForceSolution free;
            GraspTracker(spec).update(tips, w, free);
            spec.maxForceNewton = std::array<double, 3>{lim(g), lim(g), lim(g)};
            const GraspTracker t(spec);
            ForceSolution s;
            t.update(tips, w, s);
            const double ks = searchK(t, s, 4 * free.k + 20);
            if (s.feasible) {
                QVERIFY2(std::abs(ks - s.k) <= 1e-8 * (1 + s.k),
                         qPrintable(QString("%1 vs %2").arg(ks).arg(s.k)));
                ++agreedFeasible;
            } else {
                QCOMPARE(s.failure, StepFailure::OverForceLimit);
                QVERIFY(ks < 0);
                ++agreedInfeasible;
            }
        }
        QVERIFY(agreedFeasible > 20 && agreedInfeasible > 20);
    }

    void forceLimitRaisesKWhenMuAboveOne() {
        // mu = 1.8: finger 3's normal leans 50 degrees out of the contact plane and
        // its manipulation force opposes its grasping force while inside its cone,
        // so its force first falls as k grows; a limit between that minimum and its
        // force at k* can only be met by a k above k*.
        GraspSpec spec;
        spec.friction = {2.0, 0.9};
        Vec3 dir[3];
        for (int j = 0; j < 3; ++j) {
            const double a = 2 * M_PI * j / 3;
            dir[j] = Vec3(std::cos(a), std::sin(a), 0);
            spec.contacts[j].position = 0.05 * dir[j];
            spec.contacts[j].normalInward = -dir[j] + Vec3::UnitZ();  // 45 degrees out of the plane
        }
        spec.contacts[2].normalInward = -dir[2] + 1.2 * Vec3::UnitZ();
        Wrench w = Wrench::Zero();  // fm_j = F/3: 48 degrees from n_3, inside its 61-degree cone
        w.head<3>() = 3 * (0.15 * dir[2] + Vec3::UnitZ());
        const Triple tips = GraspTracker(spec).tipsInitial();
        ForceSolution free;
        GraspTracker(spec).update(tips, w, free);
        QVERIFY(free.feasible);
        const Vec3 fm = free.manipulationForce[2], fg = free.graspForce[2];
        QVERIFY(fm.dot(fg) < 0);
        const double kMin = -fm.dot(fg) / fg.squaredNorm();
        QVERIFY(kMin > free.k);
        const double atKStar = (fm + free.k * fg).norm(), lowest = (fm + kMin * fg).norm();
        spec.maxForceNewton = std::array<double, 3>{1e3, 1e3, 0.5 * (atKStar + lowest)};
        const GraspTracker t(spec);
        ForceSolution s;
        t.update(tips, w, s);
        QVERIFY(s.feasible);
        QVERIFY(s.k > free.k + 1e-6 * kMin);
        QVERIFY(std::abs(searchK(t, s, kMin + 1) - s.k) <= 1e-9 * kMin);
        QVERIFY(std::abs(s.finalForce[2].norm() - (*spec.maxForceNewton)[2]) <
                1e-12);              // on the limit
        QCOMPARE(s.limitFinger, 3);  // finger 3's limit, not a cone, set k
        QCOMPARE(free.limitFinger, 0);
    }

    void limitFingerOnlyWhenALimitSetsK() {
        // When the cones alone set k (k = max(0, a_j)), no finger is named;
        // a finger named is on its limit. Random grasps almost never need a
        // k above k* (forceLimitRaisesKWhenMuAboveOne builds one that does).
        std::mt19937 g(23);
        std::uniform_real_distribution<double> lim(3, 30);
        int raised = 0, byCones = 0;
        for (int i = 0; i < 600; ++i) {
            GraspSpec spec = feasibleGrasp(g, 0.05, 2.0);
            const Wrench w = randomWrench(g);
            const Triple tips =
                moved(GraspTracker(spec).tipsInitial(), randomRotation(g, 1.0), Vec3::Zero());
            spec.maxForceNewton = std::array<double, 3>{lim(g), lim(g), lim(g)};
            const GraspTracker t(spec);
            ForceSolution s;
            t.update(tips, w, s);
            if (!s.feasible) continue;
            const double kStar =
                std::max({0.0, s.kLowerBounds[0], s.kLowerBounds[1], s.kLowerBounds[2]});
            if (s.limitFinger == 0) {
                QCOMPARE(s.k, kStar);
                ++byCones;
                continue;
            }
            ++raised;
            QVERIFY(s.k > kStar);
            const int j = s.limitFinger - 1;
            const double limit = (*spec.maxForceNewton)[j];
            QVERIFY2(std::abs(s.finalForce[j].norm() - limit) <= 1e-9 * limit,
                     qPrintable(QString("%1 vs %2").arg(s.finalForce[j].norm()).arg(limit)));
        }
        QVERIFY2(byCones >= 200,
                 qPrintable(QString("%1 raised, %2 by cones").arg(raised).arg(byCones)));
    }
};

QTEST_APPLESS_MAIN(TestGraspTracker)
#include "tst_grasp_tracker.moc"
