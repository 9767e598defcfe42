// Grasp synthesis (core/quality/Synthesis): area-weighted seeded sampling,
// the cheap necessary test never dropping a force-closure triple, the best
// grasp equal to an exhaustive search over the same samples, the same answer
// on one thread or two, and cancel.
#include <QtTest>
#include <cmath>

#include "TestMeshes.h"
#include "quality/DirectionBound.h"
#include "quality/FrictionCone.h"
#include "quality/Synthesis.h"
#include "quality/WrenchSpace.h"

using namespace trigrasp;
using namespace trigrasp::quality;

namespace {

struct Object {
    std::vector<Vec3> v;
    std::vector<std::array<std::uint32_t, 3>> t;
    Vec3 com = Vec3::Zero();
    double length = 1.0;
};

Object fromSoup(const scene::test::Soup& s, const Vec3& com) {
    Object o{s.v, s.t, com, 0.0};
    o.length = characteristicLength(o.v, com);
    return o;
}

WrenchGrasp graspOf(const Object& o, const std::vector<SurfacePoint>& s, int i, int j, int k,
                    double mu) {
    WrenchGrasp g;
    g.contacts = {grasp::Contact{s[i].position, s[i].normalInward},
                  grasp::Contact{s[j].position, s[j].normalInward},
                  grasp::Contact{s[k].position, s[k].normalInward}};
    g.centerOfMass = o.com;
    g.characteristicLength = o.length;
    g.mu = mu;
    return g;
}

// The best epsilon L1 over every triple, by the measure itself.
double exhaustiveBest(const Object& o, const std::vector<SurfacePoint>& s, double mu) {
    WrenchSpace space;
    double best = 0.0;
    const int n = static_cast<int>(s.size());
    for (int i = 0; i < n; ++i)
        for (int j = i + 1; j < n; ++j)
            for (int k = j + 1; k < n; ++k)
                best = std::max(
                    best, space.evaluate(graspOf(o, s, i, j, k, mu), {true, false, false, false})
                              .epsilonL1);
    return best;
}

SynthesisOptions optionsFor(const Object& o, double mu) {
    SynthesisOptions opt;
    opt.mu = mu;
    opt.centerOfMass = o.com;
    opt.characteristicLength = o.length;
    opt.top = 3;
    return opt;
}

}  // namespace

class TestQualitySynthesis : public QObject {
    Q_OBJECT

private slots:
    // A box of faces 1x2, 1x3 and 2x3: each face gets samples in proportion
    // to its area. With 60 000 samples a face's count has a standard
    // deviation below 0.2 % of the total; 1 % is five of them.
    void samplingIsAreaWeightedAndSeeded() {
        const auto box = scene::test::box(Vec3(1, 2, 3));
        const auto a = sampleSurface(box.v, box.t, 60000, 42);
        const auto b = sampleSurface(box.v, box.t, 60000, 42);
        QCOMPARE(a.size(), b.size());
        for (std::size_t i = 0; i < a.size(); ++i) QCOMPARE(a[i].position, b[i].position);
        std::array<int, 3> byAxis{};
        for (const auto& p : a) {
            int axis = 0;
            p.normalInward.cwiseAbs().maxCoeff(&axis);
            byAxis[axis]++;
            // On the surface, normal inwards (towards the centre).
            QVERIFY(std::abs(std::abs(p.position[axis]) - 0.5 * Vec3(1, 2, 3)[axis]) < 1e-12);
            QVERIFY(p.normalInward.dot(p.position) < 0);
        }
        const double total = 2 * (2 + 3 + 6);
        const std::array<double, 3> expected{2 * 6 / total, 2 * 3 / total, 2 * 2 / total};
        for (int k = 0; k < 3; ++k)
            QVERIFY2(std::abs(byAxis[k] / 60000.0 - expected[k]) < 0.01,
                     qPrintable(QString("%1 %2").arg(byAxis[k] / 60000.0).arg(expected[k])));
        const auto c = sampleSurface(box.v, box.t, 10, 43);
        QVERIFY(c[0].position != a[0].position);
    }

    // For every triple of 24 samples on a cylinder and a box: whenever
    // Qhull says force closure, the direction masks at the force-closure
    // tolerance cover every direction (the test is necessary).
    void necessaryTestNeverDropsForceClosure() {
        for (const auto& soup :
             {scene::test::cylinder(0.03, 0.1, 32), scene::test::box(Vec3(0.05, 0.08, 0.12))}) {
            Vec3 centre = Vec3::Zero();
            for (const Vec3& v : soup.v) centre += v;
            const Object o = fromSoup(soup, centre / static_cast<double>(soup.v.size()));
            const auto s = sampleSurface(o.v, o.t, 24, 5);
            const DirectionSet coarse(2), fine(16);
            std::vector<DirectionMask<2>> cm;
            std::vector<DirectionMask<16>> fm;
            std::array<Vec3, kMaxEdges> edges;
            std::vector<double> w(6 * kDefaultEdges), hc(128), hf(1024);
            for (const auto& p : s) {
                coneEdges(p.normalInward, firstEdgeTangent(p.normalInward), 0.5, kDefaultEdges,
                          edges.data());
                for (int j = 0; j < kDefaultEdges; ++j)
                    Eigen::Map<Wrench6>(w.data() + 6 * j) =
                        contactWrench(edges[j], p.position, o.com, o.length);
                coarse.support(w.data(), kDefaultEdges, hc.data());
                fine.support(w.data(), kDefaultEdges, hf.data());
                cm.push_back(maskAbove<2>(hc.data(), kForceClosureTolerance));
                fm.push_back(maskAbove<16>(hf.data(), kForceClosureTolerance));
            }
            WrenchSpace space;
            int closed = 0, dropped = 0, pruned = 0;
            for (int i = 0; i < 24; ++i)
                for (int j = i + 1; j < 24; ++j)
                    for (int k = j + 1; k < 24; ++k) {
                        const bool pass = DirectionMask<2>::covers(cm[i], cm[j], cm[k]) &&
                                          DirectionMask<16>::covers(fm[i], fm[j], fm[k]);
                        const bool fc =
                            space.evaluate(graspOf(o, s, i, j, k, 0.5), {true, false, false, false})
                                .forceClosure;
                        closed += fc;
                        dropped += fc && !pass;
                        pruned += !pass;
                    }
            QCOMPARE(dropped, 0);
            QVERIFY(closed > 0);
            QVERIFY(pruned > closed);  // and it does prune
        }
    }

    // The best found equals the exhaustive best over the same samples (the
    // issue asks for 95 %; branch and bound on an upper bound is exact).
    void bestEqualsExhaustiveSearch() {
        const auto cyl = scene::test::cylinder(0.03, 0.1, 24);
        const auto box = scene::test::box(Vec3(0.05, 0.08, 0.12));
        const Object objects[] = {fromSoup(cyl, Vec3(0, 0, 0.05)), fromSoup(box, Vec3::Zero())};
        for (const Object& o : objects) {
            const auto s = sampleSurface(o.v, o.t, 18, 17);
            const double best = exhaustiveBest(o, s, 0.5);
            QVERIFY(best > 0);
            for (int threads : {1, 2}) {
                SynthesisOptions opt = optionsFor(o, 0.5);
                opt.threads = threads;
                const SynthesisResult r = synthesize(s, opt);
                QVERIFY(!r.grasps.empty());
                QVERIFY2(
                    std::abs(r.grasps[0].quality.epsilonL1 - best) <= 1e-12 * best,
                    qPrintable(QString("%1 vs %2").arg(r.grasps[0].quality.epsilonL1).arg(best)));
                QVERIFY(r.evaluated < r.triples);
                for (std::size_t g = 1; g < r.grasps.size(); ++g)
                    QVERIFY(r.grasps[g].quality.epsilonL1 <= r.grasps[g - 1].quality.epsilonL1);
            }
        }
    }

    // Beyond SynthesisOptions::exhaustiveSamples samples, the exhaustive
    // search runs over an evenly spread subset and is refined over all
    // samples; the issue asks its best to be at least 95 % of the exhaustive
    // best over the same samples. 300 samples and a subset of 100 on a
    // cylinder, a box and a sphere (the subset is coarser than the default
    // 240, which is the harder case: with 40 of 150 the box's best was
    // missed by 6 %); the exhaustive best is the branch and bound's, which
    // bestEqualsExhaustiveSearch checks against every triple.
    void spreadSearchWithinFivePercent() {
        const Object objects[] = {fromSoup(scene::test::cylinder(0.03, 0.1, 24), Vec3(0, 0, 0.05)),
                                  fromSoup(scene::test::box(Vec3(0.05, 0.08, 0.12)), Vec3::Zero()),
                                  fromSoup(scene::test::uvSphere(0.04, 24, 12), Vec3::Zero())};
        for (const Object& o : objects) {
            const auto s = sampleSurface(o.v, o.t, 300, 7);
            SynthesisOptions opt = optionsFor(o, 0.5);
            opt.exhaustiveSamples = 300;
            const SynthesisResult exact = synthesize(s, opt);
            opt.exhaustiveSamples = 100;
            const SynthesisResult spread = synthesize(s, opt);
            QCOMPARE(exact.searchedSamples, 300);
            QCOMPARE(spread.searchedSamples, 100);
            QVERIFY(!exact.grasps.empty() && !spread.grasps.empty());
            const double best = exact.grasps[0].quality.epsilonL1,
                         found = spread.grasps[0].quality.epsilonL1;
            QVERIFY2(found >= 0.95 * best && found <= best * (1 + 1e-12),
                     qPrintable(QString("%1 vs exhaustive %2").arg(found).arg(best)));
            QVERIFY(spread.evaluated < exact.evaluated);
        }
    }

    void cancelStops() {
        const auto cyl = scene::test::cylinder(0.03, 0.1, 24);
        const Object o = fromSoup(cyl, Vec3(0, 0, 0.05));
        const auto s = sampleSurface(o.v, o.t, 60, 3);
        SynthesisOptions opt = optionsFor(o, 0.5);
        int calls = 0;
        bool inRange = true;
        opt.progress = [&](double f) -> bool {
            inRange = inRange && f >= 0.0 && f <= 1.0;
            return ++calls < 3;
        };
        opt.threads = 1;
        const SynthesisResult r = synthesize(s, opt);
        QVERIFY(r.cancelled);
        QCOMPARE(calls, 3);
        QVERIFY(inRange);
    }
};

QTEST_APPLESS_MAIN(TestQualitySynthesis)
#include "tst_quality_synthesis.moc"
