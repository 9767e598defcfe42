// The wrench-space measures of core/quality against the independent
// implementation of ReferenceHull (no Qhull): epsilon in both forms, the
// volume and sigma_min to 1e-6 relative, force closure decided the same way
// in every case including the boundary ones (two contacts antipodal, the
// third anywhere), and the convergence of the linearised cone with m.
#include <QtTest>
#include <cmath>
#include <numbers>

#include "QualityTestUtil.h"
#include "ReferenceHull.h"
#include "quality/WrenchSpace.h"

using namespace trigrasp::quality;
using namespace trigrasp::quality::test;

namespace {

// Relative agreement of two measures; 1e-6 is the bound, both sides
// are exact up to round-off (~1e-13 here).
bool agree(double a, double b) { return std::abs(a - b) <= 1e-6 * std::max(std::abs(b), 1e-12); }

// Force closure as the reference decides it.
bool referenceClosure(double inside) { return inside > kForceClosureTolerance; }

// Contacts at +-x on a unit box face with normals -+x (antipodal), the third
// on the +y side at P3 with inward normal tilted by ALPHA towards +z.
WrenchGrasp antipodal(double alpha, const Vec3& p3, double mu) {
    WrenchGrasp g;
    g.mu = mu;
    g.contacts[0] = {Vec3(1, 0, 0), Vec3(-1, 0, 0)};
    g.contacts[1] = {Vec3(-1, 0, 0), Vec3(1, 0, 0)};
    g.contacts[2] = {p3, Vec3(0, -std::cos(alpha), std::sin(alpha))};
    g.characteristicLength = std::sqrt(3.0);
    return g;
}

}  // namespace

class TestQualityMeasures : public QObject {
    Q_OBJECT

private slots:
    void firstTangentIsUnitAndNormal() {
        std::mt19937 rng(3);
        std::uniform_real_distribution<double> u(-1, 1);
        for (int s = 0; s < 1000; ++s) {
            const Vec3 n = Vec3(u(rng), u(rng), u(rng)).normalized();
            const Vec3 t = firstEdgeTangent(n);
            QVERIFY(std::abs(t.norm() - 1.0) < 1e-15);
            QVERIFY(std::abs(t.dot(n)) < 1e-15);
        }
    }

    void epsilonL1AndVolumeMatchTheReference() {
        std::mt19937 rng(11);
        WrenchSpace space;
        int closed = 0, open = 0;
        for (int s = 0; s < 12; ++s) {
            const WrenchGrasp g = randomGrasp(rng);
            const WrenchQuality q = space.evaluate(g);
            const auto r = toReference(g, q.firstEdgeTangent);
            const double inside = reference::insideDistanceL1(r);
            QCOMPARE(q.forceClosure, referenceClosure(inside));
            (q.forceClosure ? closed : open)++;
            QVERIFY2(agree(q.epsilonL1, referenceClosure(inside) ? inside : 0.0),
                     qPrintable(QString("%1 vs %2").arg(q.epsilonL1).arg(inside)));
            std::vector<reference::VecX> pts;
            for (const auto& w : reference::edgeWrenches(r)) pts.emplace_back(w);
            const double v = reference::hullVolume(pts);
            QVERIFY2(agree(q.gwsVolume, v),
                     qPrintable(QString("%1 vs %2").arg(q.gwsVolume).arg(v)));
        }
        // Both kinds were compared.
        QVERIFY(closed >= 3);
        QVERIFY(open >= 1);
    }

    // Unit normal forces on every finger cancel only when the contacts face
    // each other roughly evenly: half the grasps are spread so, half random.
    void epsilonLinfMatchesTheReference() {
        std::mt19937 rng(12);
        WrenchSpace space;
        int closed = 0;
        for (int s = 0; s < 12; ++s) {
            const WrenchGrasp g = s % 2 ? randomGrasp(rng) : spreadGrasp(rng);
            const WrenchQuality q = space.evaluate(g);
            const double inside = reference::insideDistanceLinf(toReference(g, q.firstEdgeTangent));
            const double expected = referenceClosure(inside) ? inside : 0.0;
            closed += expected > 0 ? 1 : 0;
            QVERIFY2(agree(q.epsilonLinf, expected),
                     qPrintable(QString("%1 vs %2").arg(q.epsilonLinf).arg(inside)));
            // Qhull on the m^3 sums (the fallback) agrees too.
            QVERIFY(agree(space.epsilonLinfHull(g.edges), expected));
        }
        QVERIFY(closed >= 3);
    }

    void sigmaMinAndIsotropyMatchTheReference() {
        std::mt19937 rng(13);
        WrenchSpace space;
        for (int s = 0; s < 200; ++s) {
            const WrenchGrasp g = randomGrasp(rng);
            const WrenchQuality q = space.evaluate(g, {false, false, false, true});
            double iso = 0.0;
            const double smin = reference::sigmaMin(toReference(g, q.firstEdgeTangent), &iso);
            QVERIFY(agree(q.sigmaMin, smin));
            QVERIFY(agree(q.isotropy, iso));
        }
    }

    // Two antipodal contacts cannot resist a torque about their common line:
    // the third must, with both signs. Its cone touching the plane that
    // separates the signs (tilt atan(mu): the first edge lies in it) puts
    // the origin on the hull's boundary.
    void antipodalBoundaryCases() {
        const double mu = 0.5, tilt = std::atan(mu);
        WrenchSpace space;
        struct Case {
            double alpha;
            Vec3 p3;
            bool closure;
        };
        const Case cases[] = {
            {0.0, Vec3(0, 1, 0), true},           // straddles the plane
            {tilt, Vec3(0, 1, 0), false},         // touches it: on the boundary
            {tilt + 1e-3, Vec3(0, 1, 0), false},  // beyond
            {tilt - 1e-3, Vec3(0, 1, 0), true},   // just inside
            {tilt, Vec3(0.3, 1, 0), false},       // touching, moved along the line
            {tilt, Vec3(0.3, 1, -0.2), true},     // off the line's plane: the plane turns
            {0.2, Vec3(1, 0, 0), false},          // the third on the line: no torque about it
        };
        for (const Case& c : cases) {
            const WrenchGrasp g = antipodal(c.alpha, c.p3, mu);
            const WrenchQuality q = space.evaluate(g);
            const double inside = reference::insideDistanceL1(toReference(g, q.firstEdgeTangent));
            QCOMPARE(q.forceClosure, c.closure);
            QCOMPARE(referenceClosure(inside), c.closure);
            if (!c.closure) {
                QCOMPARE(q.epsilonL1, 0.0);
                QCOMPARE(q.epsilonLinf, 0.0);
            } else
                QVERIFY(agree(q.epsilonL1, inside));
        }
    }

    // The m-edge cone lies inside the circular cone and contains the circular
    // cone of mu cos(pi/m); so epsilon with mu and m edges is at most the
    // circular cone's and epsilon with mu / cos(pi/m) at least: the gap
    // closes as 1 / m^2, and the inscribed values rise with m (doubling m
    // keeps every edge).
    void convergesToTheCircularCone() {
        std::mt19937 rng(21);
        WrenchSpace space;
        int tested = 0;
        for (int s = 0; s < 40 && tested < 5; ++s) {
            WrenchGrasp g = randomGrasp(rng, 4);
            if (!space.evaluate(g).forceClosure) continue;
            ++tested;
            double previousGap = 0.0, previousLow = 0.0;
            std::vector<double> ratios;
            double gapAt8 = 0.0;
            for (int m : {4, 8, 16, 32, 64}) {
                g.edges = m;
                WrenchGrasp outer = g;
                outer.mu = g.mu / std::cos(std::numbers::pi / m);
                const double low = space.evaluate(g, {true, false, false, false}).epsilonL1;
                const double high = space.evaluate(outer, {true, false, false, false}).epsilonL1;
                QVERIFY(high >= low);
                QVERIFY(low >= previousLow * (1 - 1e-12));
                const double gap = (high - low) / high;
                if (m > 4) ratios.push_back(gap / previousGap);
                if (m == 8) gapAt8 = gap;
                previousGap = gap;
                previousLow = low;
            }
            // The gap closes as 1/m^2: a quarter per doubling (0.20 to 0.30
            // measured), so from m = 8 to 64 by about 64 (measured 34 to 65).
            for (double r : ratios) QVERIFY(r < 0.35);
            QVERIFY(previousGap < gapAt8 / 30);
        }
        QCOMPARE(tested, 5);
    }

    void badInputIsRefused() {
        WrenchSpace space;
        WrenchGrasp g = antipodal(0.0, Vec3(0, 1, 0), 0.5);
        g.edges = 3;
        QVERIFY_THROWS_EXCEPTION(trigrasp::grasp::InputError, space.evaluate(g));
        g.edges = 65;
        QVERIFY_THROWS_EXCEPTION(trigrasp::grasp::InputError, space.evaluate(g));
        g.edges = 8;
        g.mu = 0.0;
        QVERIFY_THROWS_EXCEPTION(trigrasp::grasp::InputError, space.evaluate(g));
        g.mu = 0.5;
        g.contacts[1].normalInward = Vec3::Zero();
        QVERIFY_THROWS_EXCEPTION(trigrasp::grasp::InputError, space.evaluate(g));
    }
};

QTEST_APPLESS_MAIN(TestQualityMeasures)
#include "tst_quality_measures.moc"
