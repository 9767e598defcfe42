#include "quality/Synthesis.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <mutex>
#include <random>
#include <string>
#include <thread>

#include "quality/DirectionBound.h"
#include "quality/FrictionCone.h"
#include "quality/GraspPool.h"
#include "quality/SynthesisSearch.h"
#include "quality/UnionEpsilon.h"
#include "quality/WrenchHull.h"
#include "quality/WrenchSpace.h"

namespace trigrasp::quality {

double graspDistance(const std::array<Vec3, 3>& a, const std::array<Vec3, 3>& b) {
    static constexpr int kPerm[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2},
                                        {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
    double best = std::numeric_limits<double>::infinity();
    for (const auto& p : kPerm) {
        double d = 0.0;
        for (int i = 0; i < 3; ++i) d = std::max(d, (a[i] - b[p[i]]).norm());
        best = std::min(best, d);
    }
    return best;
}

namespace {

void checkOptions(const std::vector<SurfacePoint>& samples, const SynthesisOptions& o) {
    checkEdges(o.edges);
    if (o.top < 1 || samples.size() < 3 || !(o.keepFraction >= 0.0 && o.keepFraction <= 1.0))
        throw grasp::InputError(
            Text(TG_TEXT("trigrasp::quality",
                         "synthesis: expected at least one grasp to keep, three samples and a keep "
                         "fraction in [0, 1], got %1 grasps, %2 samples and %3"),
                 {std::to_string(o.top), std::to_string(samples.size()),
                  grasp::formatNumber(o.keepFraction)}));
}

}  // namespace

namespace {

int threadCount(const SynthesisOptions& o) {
    return o.threads > 0 ? o.threads
                         : std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
}

// Branch and bound over every triple of P's samples into POOL; progress
// from FROM to TO of the whole.
void exhaustive(const detail::Prepared& p, const SynthesisOptions& o, GraspPool& pool,
                SynthesisResult& r, double from, double to) {
    SynthesisOptions scaled = o;
    if (o.progress) scaled.progress = [&](double f) { return o.progress(from + (to - from) * f); };
    detail::Shared shared(p, scaled, pool);
    const std::int64_t n = p.n;
    shared.total = n * (n - 1) * (n - 2) / 6;
    detail::seedPool(shared);
    std::vector<std::thread> team;
    for (int t = 0; t < threadCount(o); ++t)
        team.emplace_back([&shared] {
            detail::Worker w(shared);
            w.run();
        });
    for (auto& t : team) t.join();
    r.cancelled = shared.cancel.load();
    r.bounded += shared.bounded;
    r.evaluated += shared.evaluated;
}

// The exhaustive search over an evenly spread subset, then a local search
// over all samples around each of the subset's best grasps (kept in a pool
// of at least 32, so that the local search starts from many places).
void spreadThenRefine(const std::vector<SurfacePoint>& samples, const SynthesisOptions& o,
                      GraspPool& pool, int capacity, double spread, SynthesisResult& r) {
    double radius = 0.0;
    const std::vector<int> chosen = detail::spreadSubset(samples, std::max(3, o.exhaustiveSamples),
                                                         o.characteristicLength, radius);
    std::vector<SurfacePoint> subset;
    for (const int c : chosen) subset.push_back(samples[c]);
    GraspPool coarse(std::max(capacity, 32), spread, o.keepFraction);
    exhaustive(detail::prepare(subset, o), o, coarse, r, 0.0, 0.8);
    if (r.cancelled) return;
    const detail::Prepared p = detail::prepare(samples, o);
    detail::Shared shared(p, o, pool);
    const std::vector<PoolEntry> starts = coarse.sorted();
    std::vector<std::thread> team;
    for (int t = 0; t < threadCount(o); ++t)
        team.emplace_back([&] {
            detail::Worker w(shared);
            for (int e; (e = shared.next.fetch_add(1)) < static_cast<int>(starts.size()) &&
                        !shared.cancel.load();) {
                if (o.cancel && o.cancel->load(std::memory_order_relaxed)) {
                    shared.cancel = true;
                    break;
                }
                const auto& s = starts[e].samples;
                const std::array<int, 3> t{chosen[s[0]], chosen[s[1]], chosen[s[2]]};
                w.offer(t[0], t[1], t[2], starts[e].value);
                detail::refine(w, t, starts[e].value, radius);
                if (o.progress) {
                    const std::lock_guard lock(shared.progressMutex);
                    if (!o.progress(0.8 + 0.2 * (e + 1) / static_cast<double>(starts.size())))
                        shared.cancel = true;
                }
            }
            w.publish();
        });
    for (auto& t : team) t.join();
    r.cancelled = shared.cancel.load();
    r.bounded += shared.bounded;
    r.evaluated += shared.evaluated;
}

}  // namespace

SynthesisResult synthesize(const std::vector<SurfacePoint>& samples, const SynthesisOptions& o) {
    checkOptions(samples, o);
    const bool byEpsilon = o.measure == Measure::EpsilonL1;
    // Other measures are ranked over a larger pool of the best grasps by epsilon L1.
    const int capacity = byEpsilon ? o.top : std::max(50, 10 * o.top);
    const double spread = o.spread >= 0.0 ? o.spread : 0.1 * o.characteristicLength;
    GraspPool pool(capacity, spread, o.keepFraction);
    SynthesisResult r;
    const std::int64_t n = static_cast<std::int64_t>(samples.size());
    r.triples = n * (n - 1) * (n - 2) / 6;
    if (n <= std::max(3, o.exhaustiveSamples)) {
        r.searchedSamples = static_cast<int>(n);
        exhaustive(detail::prepare(samples, o), o, pool, r, 0.0, 1.0);
    } else {
        r.searchedSamples = std::max(3, o.exhaustiveSamples);
        spreadThenRefine(samples, o, pool, capacity, spread, r);
    }
    WrenchSpace space;
    for (const PoolEntry& e : pool.sorted()) {
        SynthesisGrasp g;
        g.samples = e.samples;
        g.grasp.centerOfMass = o.centerOfMass;
        g.grasp.mu = o.mu;
        g.grasp.characteristicLength = o.characteristicLength;
        g.grasp.edges = o.edges;
        for (int c = 0; c < 3; ++c)
            g.grasp.contacts[c] = {samples[e.samples[c]].position,
                                   samples[e.samples[c]].normalInward};
        g.quality = space.evaluate(g.grasp);
        if (isHoldingMeasure(o.measure))
            g.score = o.holding ? o.holding(g.grasp) : std::nullopt;
        else
            g.score = wrenchValue(g.quality, o.measure);
        r.grasps.push_back(g);
    }
    const bool smaller = smallerIsBetter(o.measure);
    std::stable_sort(r.grasps.begin(), r.grasps.end(),
                     [&](const SynthesisGrasp& a, const SynthesisGrasp& b) {
                         if (a.score.has_value() != b.score.has_value()) return a.score.has_value();
                         if (!a.score) return false;
                         return smaller ? *a.score < *b.score : *a.score > *b.score;
                     });
    if (static_cast<int>(r.grasps.size()) > o.top) r.grasps.resize(static_cast<std::size_t>(o.top));
    return r;
}

}  // namespace trigrasp::quality
