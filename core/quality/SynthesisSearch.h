// The search behind synthesize() (Synthesis.h, docs/quality.md
// "Synthesis"): each sample's polygon of edge wrenches and direction
// supports, prepared once; a hill climb over nearest samples that gives the
// bound a high threshold before the search starts; and the workers' branch
// and bound over every triple i < j < k. Internal to Synthesis.cpp.
#pragma once

#include <atomic>
#include <cstdint>
#include <mutex>
#include <vector>

#include "quality/DirectionBound.h"
#include "quality/GraspPool.h"
#include "quality/PolygonCorners.h"
#include "quality/Synthesis.h"
#include "quality/WrenchHull.h"
#include "quality/WrenchSpace.h"

namespace trigrasp::quality::detail {

inline constexpr int kCoarseWords = 2;  // 128 directions: one bitset of samples each
inline constexpr int kFineWords = 16;   // 1024 directions: tested per triple
using Coarse = DirectionMask<kCoarseWords>;
using Fine = DirectionMask<kFineWords>;

// What every worker reads: each sample's edge wrenches, polygon and supports.
struct Prepared {
    int n = 0, m = 0;
    std::vector<double> wrenches;  // n * m rows of 6 (for Qhull)
    std::vector<double> coarse;    // n * 128 supports
    std::vector<double> fine;      // n * 1024 supports
    std::vector<Vec3> positions;
    std::vector<ContactPolygon> polygons;
    std::vector<std::vector<int>> nearest;  // each sample's nearest others
};

Prepared prepare(const std::vector<SurfacePoint>& samples, const SynthesisOptions& o);

struct Shared {
    Shared(const Prepared& prepared, const SynthesisOptions& options, GraspPool& graspPool)
        : p(prepared), o(options), pool(graspPool), corners(prepared.m) {}
    const Prepared& p;
    const SynthesisOptions& o;
    GraspPool& pool;
    PolygonCorners corners;
    std::atomic<int> next{0};
    std::atomic<bool> cancel{false};
    std::atomic<std::int64_t> done{0}, bounded{0}, evaluated{0};
    std::mutex progressMutex;
    std::int64_t total = 0;
};

class Worker {
public:
    explicit Worker(Shared& s);
    /// Epsilon L1 of the triple when it is above BELOW, else a value at most BELOW.
    double evaluate(int i, int j, int k, double below);
    /// Offers the triple (any order) to the pool.
    void offer(int i, int j, int k, double value);
    /// Moves one contact at a time to one of its nearest samples while that
    /// raises epsilon; offers every step. Returns the last value.
    double climb(std::array<int, 3> t, double value);
    bool tooClose(int a, int b) const;
    /// The pool's threshold.
    double threshold() const { return s_.pool.threshold(); }
    /// Branch and bound over the triples of the first contacts it takes.
    void run();
    void publish();
    const Prepared& prepared() const { return s_.p; }

private:
    void remask();
    bool candidates(int i, int j);
    void third(int i, int j, int k, const Wrench6& axisIJ);
    void report(std::int64_t triples);

    Shared& s_;
    int words_;                        // words of a bitset of samples
    std::vector<Coarse> coarse_;       // per sample
    std::vector<Fine> fine_;           // per sample
    std::vector<std::uint64_t> bits_;  // per coarse direction, the samples above the threshold
    std::vector<std::uint64_t> cand_;  // the third contacts left for a pair
    std::vector<Wrench6> axisI_;       // axis through the first contact and each later one
    std::vector<char> axisOk_;
    std::vector<double> points_;
    WrenchHull hull_;
    double maskedAt_ = -1.0;
    std::int64_t bounded_ = 0, evaluated_ = 0;
};

/// A head start for the threshold: random triples, then hill climbs from the
/// best few (Worker::climb).
void seedPool(Shared& shared);

/// COUNT samples spread evenly over the surface (farthest-point order, by
/// position and, at a twentieth of LENGTH per unit, normal); RADIUS gets the
/// largest distance from a sample to the nearest chosen one.
std::vector<int> spreadSubset(const std::vector<SurfacePoint>& samples, int count, double length,
                              double& radius);

/// Searches around a grasp T (full-set indices): every triple of the
/// samples within RADIUS of its contacts, then a climb from the best.
/// Offers to W's pool.
void refine(Worker& w, std::array<int, 3> t, double value, double radius);

}  // namespace trigrasp::quality::detail
