// Grasp model: validation at the door, W and its null space, the initial
// grasping force (gradients, feasibility, user-given forces).
#include <QtTest>
#include <limits>

#include "GraspTestUtil.h"
#include "grasp/GraspModel.h"
#include "grasp/InitialGraspSolver.h"

using namespace trigrasp::grasp;
using namespace trigrasp::grasp::test;

namespace {

GraspSpec disc(double scale = 1.0) {
    GraspSpec s;
    for (int j = 0; j < 3; ++j) {
        const double a = 2 * M_PI * j / 3;
        const Vec3 p(std::cos(a), std::sin(a), 0);
        s.contacts[j].position = 0.05 * scale * p;
        s.contacts[j].normalInward = -p;
    }
    return s;
}

QString errorOf(const GraspSpec& s) {
    try {
        GraspTracker t(s);
    } catch (const InputError& e) {
        return QString::fromUtf8(e.what());
    }
    return {};
}

}  // namespace

class TestGraspModel : public QObject {
    Q_OBJECT
private slots:
    void rejectsBadSpecsNamingTheField_data() {
        QTest::addColumn<int>("which");
        QTest::addColumn<QString>("field");
        QTest::newRow("zero normal") << 0 << "contacts[1].normal";
        QTest::newRow("mu0 zero") << 1 << "friction.mu0";
        QTest::newRow("mu0 negative") << 2 << "friction.mu0";
        QTest::newRow("sf one") << 3 << "friction.safety_factor";
        QTest::newRow("sf zero") << 4 << "friction.safety_factor";
        QTest::newRow("nan position") << 5 << "contacts[0].position";
        QTest::newRow("inf normal") << 6 << "contacts[2].normal";
        QTest::newRow("collinear") << 7 << "contacts";
        QTest::newRow("coincident") << 8 << "contacts";
        QTest::newRow("bad force limit") << 9 << "max_force[2]";
    }
    void rejectsBadSpecsNamingTheField() {
        QFETCH(int, which);
        QFETCH(QString, field);
        GraspSpec s = disc();
        const double nan = std::numeric_limits<double>::quiet_NaN(),
                     inf = std::numeric_limits<double>::infinity();
        switch (which) {
            case 0:
                s.contacts[1].normalInward = Vec3::Zero();
                break;
            case 1:
                s.friction.mu0 = 0;
                break;
            case 2:
                s.friction.mu0 = -0.5;
                break;
            case 3:
                s.friction.safetyFactor = 1;
                break;
            case 4:
                s.friction.safetyFactor = 0;
                break;
            case 5:
                s.contacts[0].position.y() = nan;
                break;
            case 6:
                s.contacts[2].normalInward.x() = inf;
                break;
            case 7:
                s.contacts[2].position = 0.5 * (s.contacts[0].position + s.contacts[1].position);
                break;
            case 8:
                s.contacts[2].position = s.contacts[1].position;
                break;
            case 9:
                s.maxForceNewton = std::array<double, 3>{10, 10, -1};
                break;
        }
        const QString msg = errorOf(s);
        QVERIFY2(msg.startsWith(field + ":"), qPrintable(msg));
        QVERIFY2(msg.contains("expected"), qPrintable(msg));
    }

    void collinearTestIsScaleFree() {
        for (double scale : {1e-3, 1.0, 1e3}) {
            GraspSpec nearly = disc(scale);  // a triangle 1e-7 thin: collinear at every scale
            nearly.contacts[2].position =
                0.5 * (nearly.contacts[0].position + nearly.contacts[1].position) +
                Vec3(0, 0, 1e-7 * 0.05 * scale);
            QVERIFY(errorOf(nearly).startsWith("contacts:"));
            QVERIFY(errorOf(disc(scale)).isEmpty());
        }
    }

    // The shape test scales the edges first: an equilateral triangle 1e-80 m
    // across had an area of 0 (its squared cross product underflowed) and
    // was called collinear. Out of the pipeline's range, the contacts are
    // refused for their size, with the range.
    void shapeAtEveryScaleAndSizeRange() {
        const double unit = triangleShape(contactPositions(disc()));
        QVERIFY(std::abs(unit - std::sqrt(3.0) / 2) <= 1e-15);
        // The scaled coordinates are rounded anew (eps/2 each) and the shape
        // takes a few more roundings: a few eps of the unit shape, not more.
        const double eps = std::numeric_limits<double>::epsilon();
        for (double scale : {1e-300, 1e-150, 1e-80, 1e80, 1e150, 1e300}) {
            const double shape = triangleShape(contactPositions(disc(scale)));
            QVERIFY2(std::abs(shape - unit) <= 8 * eps * unit,
                     qPrintable(QString("scale %1: off by %2").arg(scale).arg(shape - unit)));
        }
        for (double scale : {1e-80, 1e80}) {
            const QString msg = errorOf(disc(scale));
            QVERIFY2(msg.startsWith("contacts: expected points between 1e-70 and 1e+70 m apart, "
                                    "got a longest distance of "),
                     qPrintable(msg));
            QVERIFY2(!msg.contains("collinear"), qPrintable(msg));
        }
        // Inside the range by a factor of two at both ends (the disc is 0.0866 * scale across).
        QVERIFY(errorOf(disc(2e-70 / 0.0866)).isEmpty());
        QVERIFY(errorOf(disc(0.5e70 / 0.0866)).isEmpty());
    }

    void nullBasisSpansTheNullSpaceOfW() {
        std::mt19937 g(1);
        for (int i = 0; i < 50; ++i) {
            const GraspSpec s = randomGrasp(g);
            const Triple p = contactPositions(s);
            const GraspMatrix w = graspMatrix(p);
            const NullBasis n = nullBasis(p);
            double reach = 0;
            for (const Vec3& r : p) reach = std::max(reach, r.norm());
            // W N sums three products of size |r| * edge: round-off ~ eps |r| edge.
            QVERIFY((w * n).norm() <= 16 * std::numeric_limits<double>::epsilon() * reach * reach);
            Eigen::JacobiSVD<Eigen::MatrixXd> svd(w);
            QCOMPARE(svd.rank(), 6);  // so the null space is exactly 3-D
            Eigen::JacobiSVD<Eigen::MatrixXd> svdN(n);
            QCOMPARE(svdN.rank(), 3);
        }
    }

    void gradientsMatchFiniteDifferences() {
        std::mt19937 g(2);
        std::uniform_real_distribution<double> u(-1, 1);
        for (int i = 0; i < 20; ++i) {
            const GraspSpec s = randomGrasp(g);
            InitialGraspProblem p{nullBasis(contactPositions(s)), validatedNormals(s), 1.5};
            const Vec3 l(10 * u(g), 10 * u(g), 10 * u(g));
            Vec3 grad;
            p.objective(l, &grad);
            double c[7], cp[7], cm[7];
            Eigen::Matrix<double, 7, 3> cg;
            p.constraints(l, c, &cg);
            const double h = 1e-5 * l.norm();
            for (int k = 0; k < 3; ++k) {
                Vec3 e = Vec3::Zero();
                e[k] = h;
                const double fd =
                    (p.objective(l + e, nullptr) - p.objective(l - e, nullptr)) / (2 * h);
                // central differences: truncation ~h^2 f''' and rounding ~eps f / h, both
                // below 1e-7 of the gradient scale for these smooth functions.
                QVERIFY2(std::abs(fd - grad[k]) <= 1e-6 * (1 + grad.norm()),
                         qPrintable(QString::number(fd - grad[k])));
                p.constraints(l + e, cp, nullptr);
                p.constraints(l - e, cm, nullptr);
                for (int r = 0; r < 7; ++r) {
                    const double fdc = (cp[r] - cm[r]) / (2 * h);
                    QVERIFY(std::abs(fdc - cg(r, k)) <= 1e-6 * (1 + cg.row(r).norm()));
                }
            }
        }
    }

    void initialGraspIsFeasibleAndNormalised() {
        std::mt19937 g(3);
        int feasible = 0;
        for (int i = 0; i < 40; ++i) {
            const GraspSpec s = randomGrasp(g);
            const GraspTracker t(s);
            const InitialGrasp& ig = t.initial();
            QCOMPARE(ig.feasible, ig.maxMargin > 0);
            if (!ig.feasible) continue;
            ++feasible;
            const Triple p = t.tipsInitial();
            Vec3 f = Vec3::Zero(), m = Vec3::Zero();
            double total2 = 0;
            const double muG = s.friction.safetyFactor * s.friction.safetyFactor * s.friction.mu0;
            for (int j = 0; j < 3; ++j) {
                f += ig.graspForce[j];
                m += p[j].cross(ig.graspForce[j]);
                total2 += ig.graspForce[j].squaredNorm();
                // SLSQP constraint tolerance 1e-10 on forces of size ~0.6.
                QVERIFY(inCone(ig.graspForce[j], t.spec().contacts[j].normalInward, muG, 1e-9));
            }
            QVERIFY(std::abs(std::sqrt(total2) - 1) < 1e-12);
            QVERIFY(f.norm() < 1e-14 && m.norm() < 1e-14);  // N lambda is internal by construction
            const MaxMarginResult mm = maxMargin(p, validatedNormals(s), muG);
            const Triple start = internalForces(nullBasis(p), mm.lambda);
            const double start2 =
                start[0].squaredNorm() + start[1].squaredNorm() + start[2].squaredNorm();
            // the best feasible start is kept, so SLSQP never ends worse than the max-margin point
            QVERIFY(ig.objective <= equalityObjective(start) / start2 + 1e-15);
        }
        QVERIFY(feasible >= 20);
    }

    // Eq 8 has no feasible descent at the returned lambda: around it (on
    // the sphere |N lambda| = 1) no probe that lies in every grasp cone has
    // a lower objective. Grasps of 1 mm to 100 m radius, placed up to 4
    // radii from the origin. SLSQP used to stop early, round-off limited,
    // on about 3 % of grasps (objective 0.40 where 0.13 was reachable), and
    // at 100 m far more often.
    void initialGraspHasNoFeasibleDescent() {
        std::mt19937 g(11);
        std::uniform_real_distribution<double> u(-1, 1);
        std::uniform_real_distribution<double> mu(0.3, 2.0), sf(0.5, 0.99);
        const double radii[] = {1e-3, 0.05, 1.0, 100.0};
        int feasible = 0, worse = 0;
        double worst = 0;
        for (int i = 0; i < 400; ++i) {
            // Contacts anywhere in a cube, normals towards the centroid tilted
            // by up to about 40 degrees: grasps whose best forces are unequal.
            const double r = radii[i % 4];
            GraspSpec s;
            s.friction.mu0 = mu(g);
            s.friction.safetyFactor = sf(g);
            const Vec3 centre = 4 * r * Vec3(u(g), u(g), u(g));
            for (auto& c : s.contacts) c.position = centre + r * Vec3(u(g), u(g), u(g));
            const Vec3 mid =
                (s.contacts[0].position + s.contacts[1].position + s.contacts[2].position) / 3;
            for (auto& c : s.contacts)
                c.normalInward = (mid - c.position).normalized() + 0.7 * Vec3(u(g), u(g), u(g));
            try {
                validatedNormals(s);
            } catch (const InputError&) {
                continue;  // a thin triangle
            }
            const GraspTracker t(s);
            const InitialGrasp& ig = t.initial();
            if (!ig.feasible) continue;
            ++feasible;
            const NullBasis n = nullBasis(t.tipsInitial());
            const double muG = s.friction.safetyFactor * s.friction.safetyFactor * s.friction.mu0;
            bool found = false;
            for (const double step : {1e-1, 1e-2, 1e-4, 1e-6})
                for (int probe = 0; probe < 200; ++probe) {
                    Vec3 lambda = ig.lambda + step * ig.lambda.norm() * Vec3(u(g), u(g), u(g));
                    lambda /= (n * lambda).norm();
                    const Triple f = internalForces(n, lambda);
                    bool inside = true;
                    for (int j = 0; j < 3; ++j)
                        inside =
                            inside && inCone(f[j], t.spec().contacts[j].normalInward, muG, 0.0);
                    if (!inside) continue;
                    const double lower = ig.objective - equalityObjective(f);
                    worst = std::max(worst, lower);
                    found = found || lower > 1e-9;
                }
            worse += found;
        }
        QVERIFY2(feasible >= 100, qPrintable(QString::number(feasible)));
        QVERIFY2(worse == 0,
                 qPrintable(QStringLiteral("%1 of %2 grasps have a feasible descent (largest %3)")
                                .arg(worse)
                                .arg(feasible)
                                .arg(worst)));
    }

    // Regression: assets/scenes/screwdriver.trigrasp.json (identity pose, so
    // object frame = task frame) was declared infeasible ("contact 2 fails
    // worst, margin -0.20", the margin at y = 0) because NLopt returned an
    // early iterate: SLSQP's last iterates violate t <= margin_j by ~3e-14,
    // above the 1e-14 tolerance. lambda = (1, 1, 4) already has grasp-cone
    // margins +0.070, +0.011, +0.043 N (sum of normal forces 0.385 N).
    void screwdriverGraspIsFeasible() {
        const Triple p{Vec3(0.095, 0.004094, 0.015), Vec3(0.033007, 0.014511, 0.015),
                       Vec3(0.036027, -0.014578, 0.015)};
        const Triple n{Vec3(-1, 0, 0), Vec3(0.022148, -0.996673, -0.07844).normalized(),
                       Vec3(0.022148, 0.996673, -0.07844).normalized()};
        const double muG = 0.9 * 0.9 * 0.8;
        const Triple hand = internalForces(nullBasis(p), Vec3(1, 1, 4));
        double sumFn = 0, handWorst = 1e300;
        for (int j = 0; j < 3; ++j) sumFn += hand[j].dot(n[j]);
        for (int j = 0; j < 3; ++j)
            handWorst = std::min(handWorst, coneMargin(hand[j], n[j], muG) / sumFn);
        QVERIFY(handWorst > 0.028);  // 0.01099 N / 0.3846 N
        const MaxMarginResult mm = maxMargin(p, n, muG);
        QVERIFY(mm.margin >= handWorst);
        QVERIFY(mm.margin > 0.12);  // optimum 0.120736 (all three margins equal there)
        GraspSpec s;
        s.friction = {0.8, 0.9};
        for (int j = 0; j < 3; ++j) s.contacts[j] = {p[j], n[j]};
        const GraspTracker t(s);
        QVERIFY2(t.initial().feasible, t.initial().reason.english().c_str());
    }

    // The max-margin optimum is at least the best of many random internal
    // forces (the optimum is global: the problem is concave); a check that
    // returned an early iterate fails this on some grasps.
    void maxMarginBeatsRandomSearch() {
        std::mt19937 g(11);
        std::normal_distribution<double> nd;
        for (int i = 0; i < 60; ++i) {
            GraspSpec s = randomGrasp(g);
            const Triple p = contactPositions(s), n = validatedNormals(s);
            const double muG = s.friction.safetyFactor * s.friction.safetyFactor * s.friction.mu0;
            const NullBasis b = nullBasis(p);
            double best = -1e300;
            for (int k = 0; k < 3000; ++k) {
                const Triple f = internalForces(b, Vec3(nd(g), nd(g), nd(g)));
                double sumFn = 0, worst = 1e300;
                for (int j = 0; j < 3; ++j) sumFn += f[j].dot(n[j]);
                if (!(sumFn > 0)) continue;
                for (int j = 0; j < 3; ++j)
                    worst = std::min(worst, coneMargin(f[j], n[j], muG) / sumFn);
                best = std::max(best, worst);
            }
            const MaxMarginResult mm = maxMargin(p, n, muG);
            // margins per unit normal force are O(1); SLSQP stops within 1e-12 of the optimum
            QVERIFY2(mm.margin >= best - 1e-12,
                     qPrintable(QString("grasp %1: %2 < %3").arg(i).arg(mm.margin).arg(best)));
        }
    }

    void infeasibleGraspNamesTheWorstContact() {
        GraspSpec s = disc();
        s.friction.mu0 = 0.3;
        s.contacts[1].normalInward += Vec3(0, 0, 2.0);  // 63 degrees out of the contact plane
        s.contacts[2].normalInward += Vec3(0, 0, 0.5);  // 27 degrees: also outside sf^2 mu0
        const GraspTracker t(s);
        QVERIFY(!t.initial().feasible);
        QCOMPARE(t.initial().worstContact, 2);
        QVERIFY(QString::fromStdString(t.initial().reason.english()).contains("finger 2"));
        ForceSolution out;
        t.update(t.tipsInitial(), Wrench::Zero(), out);
        QVERIFY(!out.feasible);
    }

    void userInitialForceIsValidatedAndLambdaRecovered() {
        std::mt19937 g(4);
        GraspSpec s = randomGrasp(g);
        while (!GraspTracker(s).initial().feasible) s = randomGrasp(g);
        const GraspTracker solved(s);
        GraspSpec given = s;
        given.initialGraspForce = solved.initial().graspForce;
        const GraspTracker adopted(given);
        // N lambda = Fg solved by normal equations: error ~ eps cond(N)^2 / |N|.
        QVERIFY((adopted.initial().lambda - solved.initial().lambda).norm() <=
                1e-9 * solved.initial().lambda.norm());
        QVERIFY(std::abs(adopted.initial().objective - solved.initial().objective) < 1e-12);
        GraspSpec unbalanced = given;
        (*unbalanced.initialGraspForce)[0] *= 1.01;
        QVERIFY(errorOf(unbalanced).startsWith("initial_grasp_force:"));
        GraspSpec outside = given;  // a legal internal force pulling on every finger
        for (auto& f : *outside.initialGraspForce) f = -f;
        QVERIFY(errorOf(outside).startsWith("initial_grasp_force[0]:"));
    }

    // The finger an infeasible grasp's reason names is the one the banner
    // and the results name (worstContact): with only finger 1 leaning out of
    // the contact plane, the reason said "contact 1" and the banner the
    // max-margin problem's worst finger, another one.
    void infeasibleReasonAndWorstFingerAgree() {
        GraspSpec spec;
        spec.friction = {0.6, 0.9};  // half-angle atan(0.486) = 25.9 degrees
        for (int j = 0; j < 3; ++j) {
            const double a = 2 * M_PI * j / 3;
            spec.contacts[j].position = Vec3(0.05 * std::cos(a), 0.05 * std::sin(a), 0);
            spec.contacts[j].normalInward = Vec3(-std::cos(a), -std::sin(a), 0);
        }
        spec.contacts[0].normalInward =
            Vec3(-std::cos(M_PI / 6), 0, std::sin(M_PI / 6));  // 30 degrees out
        Triple tips;
        for (int j = 0; j < 3; ++j) tips[j] = spec.contacts[j].position;
        const InitialGrasp g = solveInitialGrasp(tips, validatedNormals(spec), spec.friction);
        QVERIFY(!g.feasible);
        QVERIFY2(g.reason.english().find(
                     "finger 1: its cone axis leaves the contact plane by 30 degrees") !=
                     std::string::npos,
                 g.reason.english().c_str());
        QCOMPARE(g.worstContact, 1);
    }
};

QTEST_APPLESS_MAIN(TestGraspModel)
#include "tst_grasp_model.moc"
