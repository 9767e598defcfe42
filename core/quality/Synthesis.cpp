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

constexpr int kCoarseWords = 2;  // 128 directions: the test every triple meets
constexpr int kFineWords = 16;   // 1024 directions: for the coarse test's survivors
using Coarse = DirectionMask<kCoarseWords>;
using Fine = DirectionMask<kFineWords>;

// What every worker reads: each sample's edge wrenches and supports.
struct Prepared {
    int n = 0, m = 0;
    std::vector<double> wrenches;  // n * m rows of 6
    std::vector<double> coarse;    // n * 128 supports
    std::vector<double> fine;      // n * 1024 supports
    std::vector<Vec3> positions;
    std::vector<ContactPolygon> polygons;  // n
};

Prepared prepare(const std::vector<SurfacePoint>& samples, const SynthesisOptions& o) {
    Prepared p;
    p.n = static_cast<int>(samples.size());
    p.m = o.edges;
    const DirectionSet coarse(kCoarseWords), fine(kFineWords);
    p.wrenches.resize(static_cast<std::size_t>(p.n) * p.m * 6);
    p.coarse.resize(static_cast<std::size_t>(p.n) * coarse.size());
    p.fine.resize(static_cast<std::size_t>(p.n) * fine.size());
    std::array<Vec3, kMaxEdges> edges;
    for (int s = 0; s < p.n; ++s) {
        const Vec3 n = samples[s].normalInward.normalized();
        coneEdges(n, firstEdgeTangent(n), o.mu, p.m, edges.data());
        double* w = p.wrenches.data() + static_cast<std::size_t>(s) * p.m * 6;
        for (int j = 0; j < p.m; ++j)
            Eigen::Map<Wrench6>(w + 6 * j) = contactWrench(edges[j], samples[s].position,
                                                           o.centerOfMass, o.characteristicLength);
        coarse.support(w, p.m, p.coarse.data() + static_cast<std::size_t>(s) * coarse.size());
        fine.support(w, p.m, p.fine.data() + static_cast<std::size_t>(s) * fine.size());
        p.positions.push_back(samples[s].position);
        p.polygons.push_back(
            contactPolygon(samples[s].position, n, o.mu, o.centerOfMass, o.characteristicLength));
    }
    return p;
}

struct Shared {
    Shared(const Prepared& prepared, const SynthesisOptions& options, GraspPool& graspPool)
        : p(prepared), o(options), pool(graspPool) {}
    const Prepared& p;
    const SynthesisOptions& o;
    GraspPool& pool;
    std::atomic<int> next{0};
    std::atomic<bool> cancel{false};
    std::atomic<std::int64_t> done{0}, bounded{0}, evaluated{0};
    std::mutex progressMutex;
    std::int64_t total = 0;
};

class Worker {
public:
    explicit Worker(Shared& s)
        : s_(s),
          coarse_(static_cast<std::size_t>(s.p.n)),
          fine_(static_cast<std::size_t>(s.p.n)),
          points_(static_cast<std::size_t>(3 * s.p.m * 6)) {}

    double evaluate(int i, int j, int k) {
        ++evaluated_;
        ConePolygons polygons;
        polygons.m = s_.p.m;
        const int idx3[3] = {i, j, k};
        for (int c = 0; c < 3; ++c) {
            const ContactPolygon& q = s_.p.polygons[idx3[c]];
            polygons.a[c] = q.a;
            polygons.b[c] = q.b;
            polygons.c[c] = q.c;
        }
        if (const auto d = unionInsideDistance(polygons)) return *d;
        const std::size_t block = static_cast<std::size_t>(s_.p.m) * 6;
        const int idx[3] = {i, j, k};
        for (int c = 0; c < 3; ++c)
            std::copy_n(s_.p.wrenches.data() + idx[c] * block, block, points_.data() + c * block);
        const HullResult h = hull_.compute(points_.data(), 3 * s_.p.m, false);
        return h.fullDimensional ? h.insideDistance : 0.0;
    }

    void offer(int i, int j, int k, double value) {
        s_.pool.offer(
            {{i, j, k}, {s_.p.positions[i], s_.p.positions[j], s_.p.positions[k]}, value});
    }

    void run() {
        const int n = s_.p.n;
        for (;;) {
            const int i = s_.next.fetch_add(1);
            if (i >= n - 2 || s_.cancel.load()) break;
            remask();
            const Coarse ci = coarse_[i];
            for (int j = i + 1; j < n - 1; ++j) {
                if (s_.o.cancel && s_.o.cancel->load(std::memory_order_relaxed)) {
                    s_.cancel = true;
                    break;
                }
                if (tooClose(i, j)) continue;
                const Coarse cj = coarse_[j];
                for (int k = j + 1; k < n; ++k) {
                    if (!Coarse::covers(ci, cj, coarse_[k])) continue;
                    ++bounded_;
                    if (!Fine::covers(fine_[i], fine_[j], fine_[k]) || tooClose(i, k) ||
                        tooClose(j, k))
                        continue;
                    const double v = evaluate(i, j, k);
                    if (v > s_.pool.threshold()) offer(i, j, k, v);
                }
            }
            const std::int64_t rest = n - i - 1;
            report(rest * (rest - 1) / 2);
        }
        s_.bounded += bounded_;
        s_.evaluated += evaluated_;
    }

private:
    bool tooClose(int a, int b) const {
        return s_.o.minDistance > 0.0 &&
               (s_.p.positions[a] - s_.p.positions[b]).norm() < s_.o.minDistance;
    }

    // Masks at the pool's threshold; rebuilt when it has grown by 1 %
    // (a stale, lower threshold only lets more triples through).
    void remask() {
        const double t = s_.pool.threshold();
        if (maskedAt_ >= 0.0 && t <= maskedAt_ * 1.01) return;
        maskedAt_ = t;
        for (int s = 0; s < s_.p.n; ++s) {
            coarse_[s] = maskAbove<kCoarseWords>(s_.p.coarse.data() + s * 64 * kCoarseWords, t);
            fine_[s] = maskAbove<kFineWords>(s_.p.fine.data() + s * 64 * kFineWords, t);
        }
    }

    void report(std::int64_t triples) {
        const std::int64_t done = s_.done += triples;
        if (!s_.o.progress) return;
        const std::lock_guard lock(s_.progressMutex);
        if (!s_.o.progress(s_.total ? static_cast<double>(done) / s_.total : 1.0)) s_.cancel = true;
    }

    Shared& s_;
    std::vector<Coarse> coarse_;
    std::vector<Fine> fine_;
    std::vector<double> points_;
    WrenchHull hull_;
    double maskedAt_ = -1.0;
    std::int64_t bounded_ = 0, evaluated_ = 0;
};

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

SynthesisResult synthesize(const std::vector<SurfacePoint>& samples, const SynthesisOptions& o) {
    checkOptions(samples, o);
    const Prepared p = prepare(samples, o);
    const bool byEpsilon = o.measure == Measure::EpsilonL1;
    // Other measures are ranked over a larger pool of the best grasps by epsilon L1.
    const int capacity = byEpsilon ? o.top : std::max(50, 10 * o.top);
    const double spread = o.spread >= 0.0 ? o.spread : 0.1 * o.characteristicLength;
    GraspPool pool(capacity, spread, o.keepFraction);
    Shared shared(p, o, pool);
    const std::int64_t n = p.n;
    shared.total = n * (n - 1) * (n - 2) / 6;
    {
        // A head start for the threshold: a few hundred triples drawn at random.
        Worker seed(shared);
        std::mt19937_64 rng(0x5eedULL + static_cast<std::uint64_t>(n));
        for (int t = 0; t < 500; ++t) {
            std::array<int, 3> idx{static_cast<int>(rng() % n), static_cast<int>(rng() % n),
                                   static_cast<int>(rng() % n)};
            std::sort(idx.begin(), idx.end());
            if (idx[0] == idx[1] || idx[1] == idx[2]) continue;
            const double v = seed.evaluate(idx[0], idx[1], idx[2]);
            if (v > pool.threshold()) seed.offer(idx[0], idx[1], idx[2], v);
        }
    }
    const int threads = o.threads > 0
                            ? o.threads
                            : std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
    std::vector<std::thread> team;
    for (int t = 0; t < threads; ++t)
        team.emplace_back([&shared] {
            Worker w(shared);
            w.run();
        });
    for (auto& t : team) t.join();

    SynthesisResult r;
    r.cancelled = shared.cancel.load();
    r.triples = shared.total;
    r.bounded = shared.bounded;
    r.evaluated = shared.evaluated;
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
