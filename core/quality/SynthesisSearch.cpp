#include "quality/SynthesisSearch.h"

#include <algorithm>
#include <bit>
#include <random>

#include "quality/FrictionCone.h"
#include "quality/UnionEpsilon.h"

namespace trigrasp::quality::detail {

namespace {

constexpr int kNearest = 12;     // samples a climb may move a contact to
constexpr int kRefineSteps = 6;  // searches around a grasp as it moves

// A pair-axis bound (DirectionBound.h) this far below the threshold drops a
// triple: the computed axis leaves the two contacts' wrenches ~1e-16 off zero.
constexpr double kAxisSlack = 1e-12;

void nearestSamples(Prepared& p) {
    p.nearest.assign(static_cast<std::size_t>(p.n), {});
    const int k = std::min(kNearest, p.n - 1);
    std::vector<std::pair<double, int>> d(static_cast<std::size_t>(p.n));
    for (int s = 0; s < p.n; ++s) {
        for (int t = 0; t < p.n; ++t)
            d[t] = {t == s ? std::numeric_limits<double>::infinity()
                           : (p.positions[s] - p.positions[t]).squaredNorm(),
                    t};
        std::partial_sort(d.begin(), d.begin() + k, d.end());
        for (int q = 0; q < k; ++q) p.nearest[s].push_back(d[q].second);
    }
}

}  // namespace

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
    nearestSamples(p);
    return p;
}

Worker::Worker(Shared& s)
    : s_(s),
      words_((s.p.n + 63) / 64),
      coarse_(static_cast<std::size_t>(s.p.n)),
      fine_(static_cast<std::size_t>(s.p.n)),
      bits_(static_cast<std::size_t>(64 * kCoarseWords * words_)),
      cand_(static_cast<std::size_t>(words_)),
      axisI_(static_cast<std::size_t>(s.p.n)),
      axisOk_(static_cast<std::size_t>(s.p.n)),
      points_(static_cast<std::size_t>(3 * s.p.m * 6)) {}

double Worker::evaluate(int i, int j, int k, double below) {
    ++evaluated_;
    ConePolygons polygons;
    polygons.m = s_.p.m;
    const int idx[3] = {i, j, k};
    for (int c = 0; c < 3; ++c) {
        const ContactPolygon& q = s_.p.polygons[idx[c]];
        polygons.a[c] = q.a;
        polygons.b[c] = q.b;
        polygons.c[c] = q.c;
    }
    if (const auto d = unionInsideDistance(polygons, below)) return *d;
    const std::size_t block = static_cast<std::size_t>(s_.p.m) * 6;
    for (int c = 0; c < 3; ++c)
        std::copy_n(s_.p.wrenches.data() + idx[c] * block, block, points_.data() + c * block);
    const HullResult h = hull_.compute(points_.data(), 3 * s_.p.m, false);
    return h.fullDimensional ? h.insideDistance : 0.0;
}

void Worker::offer(int i, int j, int k, double value) {
    std::array<int, 3> t{i, j, k};
    std::sort(t.begin(), t.end());
    s_.pool.offer({t, {s_.p.positions[t[0]], s_.p.positions[t[1]], s_.p.positions[t[2]]}, value});
}

double Worker::climb(std::array<int, 3> t, double value) {
    for (bool moved = true; moved;) {
        moved = false;
        for (int c = 0; c < 3 && !moved; ++c) {
            const int a = t[(c + 1) % 3], b = t[(c + 2) % 3];
            for (const int s : s_.p.nearest[t[c]]) {
                if (s == a || s == b || tooClose(s, a) || tooClose(s, b)) continue;
                const double v = evaluate(s, a, b, value);
                if (v <= value) continue;
                t[c] = s;
                value = v;
                moved = true;
                offer(t[0], t[1], t[2], v);
                break;
            }
        }
    }
    return value;
}

bool Worker::tooClose(int a, int b) const {
    return s_.o.minDistance > 0.0 &&
           (s_.p.positions[a] - s_.p.positions[b]).norm() < s_.o.minDistance;
}

// Masks and direction bitsets at the pool's threshold; rebuilt when it has
// grown by 1 % (a stale, lower threshold only lets more triples through).
void Worker::remask() {
    const double t = s_.pool.threshold();
    if (maskedAt_ >= 0.0 && t <= maskedAt_ * 1.01) return;
    maskedAt_ = t;
    constexpr int dirs = 64 * kCoarseWords;
    std::fill(bits_.begin(), bits_.end(), 0);
    for (int s = 0; s < s_.p.n; ++s) {
        const double* h = s_.p.coarse.data() + static_cast<std::size_t>(s) * dirs;
        coarse_[s] = maskAbove<kCoarseWords>(h, t);
        fine_[s] = maskAbove<kFineWords>(
            s_.p.fine.data() + static_cast<std::size_t>(s) * 64 * kFineWords, t);
        for (int d = 0; d < dirs; ++d)
            if (h[d] > t) bits_[d * words_ + s / 64] |= std::uint64_t{1} << (s % 64);
    }
}

// The third contacts k > j whose supports cover every coarse direction the
// pair leaves below the threshold; false when there are none.
bool Worker::candidates(int i, int j) {
    const int first = (j + 1) / 64, n = s_.p.n;
    if (j + 1 >= n) return false;
    for (int w = first; w < words_; ++w) cand_[w] = ~std::uint64_t{0};
    cand_[first] &= ~std::uint64_t{0} << ((j + 1) % 64);
    if (n % 64) cand_[words_ - 1] &= (std::uint64_t{1} << (n % 64)) - 1;
    for (int cw = 0; cw < kCoarseWords; ++cw) {
        std::uint64_t open = ~(coarse_[i].bits[cw] | coarse_[j].bits[cw]);
        while (open) {
            const int d = 64 * cw + std::countr_zero(open);
            open &= open - 1;
            const std::uint64_t* b = bits_.data() + static_cast<std::size_t>(d) * words_;
            std::uint64_t any = 0;
            for (int w = first; w < words_; ++w) any |= cand_[w] &= b[w];
            if (!any) return false;
        }
    }
    return true;
}

void Worker::third(int i, int j, int k, const Wrench6& axisIJ) {
    ++bounded_;
    const double t = s_.pool.threshold() - kAxisSlack;
    const auto bound = [&](int c, const Wrench6& u) {
        const ContactPolygon& q = s_.p.polygons[c];
        return s_.corners.both(u.dot(q.a), u.dot(q.b), u.dot(q.c));
    };
    if (axisOk_[j] && bound(k, axisIJ) <= t) return;
    if (axisOk_[k] && bound(j, axisI_[k]) <= t) return;
    if (!Fine::covers(fine_[i], fine_[j], fine_[k]) || tooClose(i, k) || tooClose(j, k)) return;
    Wrench6 u;
    if (pairAxis(s_.p.positions[j], s_.p.positions[k], s_.o.centerOfMass, s_.o.characteristicLength,
                 u) &&
        bound(i, u) <= t)
        return;
    const double below = s_.pool.threshold();
    const double v = evaluate(i, j, k, below);
    if (v > below) offer(i, j, k, v);
}

void Worker::run() {
    const int n = s_.p.n;
    const Vec3& c = s_.o.centerOfMass;
    const double length = s_.o.characteristicLength;
    for (;;) {
        const int i = s_.next.fetch_add(1);
        if (i >= n - 2 || s_.cancel.load()) break;
        remask();
        for (int k = i + 1; k < n; ++k)
            axisOk_[k] = pairAxis(s_.p.positions[i], s_.p.positions[k], c, length, axisI_[k]);
        for (int j = i + 1; j < n - 1; ++j) {
            if (s_.o.cancel && s_.o.cancel->load(std::memory_order_relaxed)) {
                s_.cancel = true;
                break;
            }
            if (tooClose(i, j) || !candidates(i, j)) continue;
            const Wrench6& axisIJ = axisI_[j];
            for (int w = (j + 1) / 64; w < words_; ++w)
                for (std::uint64_t b = cand_[w]; b; b &= b - 1)
                    third(i, j, 64 * w + std::countr_zero(b), axisIJ);
        }
        const std::int64_t rest = n - i - 1;
        report(rest * (rest - 1) / 2);
    }
    publish();
}

void Worker::publish() {
    s_.bounded += bounded_;
    s_.evaluated += evaluated_;
    bounded_ = evaluated_ = 0;
}

void Worker::report(std::int64_t triples) {
    const std::int64_t done = s_.done += triples;
    if (!s_.o.progress) return;
    const std::lock_guard lock(s_.progressMutex);
    if (!s_.o.progress(s_.total ? static_cast<double>(done) / s_.total : 1.0)) s_.cancel = true;
}

void seedPool(Shared& shared) {
    Worker seed(shared);
    const int n = shared.p.n;
    std::mt19937_64 rng(0x5eedULL + static_cast<std::uint64_t>(n));
    std::vector<std::pair<double, std::array<int, 3>>> found;
    for (int t = 0; t < 500; ++t) {
        std::array<int, 3> idx{static_cast<int>(rng() % n), static_cast<int>(rng() % n),
                               static_cast<int>(rng() % n)};
        std::sort(idx.begin(), idx.end());
        if (idx[0] == idx[1] || idx[1] == idx[2]) continue;
        const double v = seed.evaluate(idx[0], idx[1], idx[2], kForceClosureTolerance);
        if (v <= kForceClosureTolerance) continue;
        found.push_back({v, idx});
        if (v > shared.pool.threshold()) seed.offer(idx[0], idx[1], idx[2], v);
    }
    // Climb from the best few: a grasp near the best one raises the
    // threshold before the exhaustive search, so that it bounds early.
    std::sort(found.begin(), found.end(), [](const auto& a, const auto& b) { return a > b; });
    for (std::size_t s = 0; s < found.size() && s < 8; ++s)
        seed.climb(found[s].second, found[s].first);
    seed.publish();
}

std::vector<int> spreadSubset(const std::vector<SurfacePoint>& samples, int count, double length,
                              double& radius) {
    const int n = static_cast<int>(samples.size());
    const double w2 = 0.0025 * length * length;  // (length / 20)^2 per unit of normal
    const auto distance = [&](int a, int b) {
        return (samples[a].position - samples[b].position).squaredNorm() +
               w2 * (samples[a].normalInward - samples[b].normalInward).squaredNorm();
    };
    std::vector<int> chosen{0}, cell(static_cast<std::size_t>(n), 0);
    std::vector<double> nearest(static_cast<std::size_t>(n));
    for (int s = 0; s < n; ++s) nearest[s] = distance(0, s);
    while (static_cast<int>(chosen.size()) < std::min(count, n)) {
        const int far =
            static_cast<int>(std::max_element(nearest.begin(), nearest.end()) - nearest.begin());
        chosen.push_back(far);
        for (int s = 0; s < n; ++s)
            if (const double d = distance(far, s); d < nearest[s]) {
                nearest[s] = d;
                cell[s] = far;
            }
    }
    radius = 0.0;
    for (int s = 0; s < n; ++s)
        radius = std::max(radius, (samples[s].position - samples[cell[s]].position).norm());
    return chosen;
}

void refine(Worker& w, std::array<int, 3> t, double value, double radius) {
    const auto& positions = w.prepared().positions;
    const int n = static_cast<int>(positions.size());
    std::array<std::vector<int>, 3> near;
    // Every triple of the samples within RADIUS of each contact, again
    // around the best found while that moves (each step moves a contact by
    // at most RADIUS, so a few steps cross a face).
    for (int step = 0; step < kRefineSteps; ++step) {
        for (int c = 0; c < 3; ++c) {
            near[c].clear();
            for (int s = 0; s < n; ++s)
                if ((positions[s] - positions[t[c]]).norm() <= radius) near[c].push_back(s);
        }
        const std::array<int, 3> from = t;
        for (const int a : near[0])
            for (const int b : near[1]) {
                if (b == a || w.tooClose(a, b)) continue;
                for (const int c : near[2]) {
                    if (c == a || c == b || w.tooClose(a, c) || w.tooClose(b, c)) continue;
                    const double below = std::max(w.threshold(), value);
                    const double v = w.evaluate(a, b, c, below);
                    if (v <= below) continue;
                    w.offer(a, b, c, v);
                    t = {a, b, c};
                    value = v;
                }
            }
        if (t == from) break;
    }
    w.climb(t, value);
}

}  // namespace trigrasp::quality::detail
