// The best grasps found so far during synthesis, kept spread over the
// surface (non-maximum suppression by contact distance, applied online), and
// the threshold a new triple must beat to enter. Thread-safe.
#pragma once

#include <array>
#include <atomic>
#include <mutex>
#include <vector>

#include "quality/QualityTypes.h"

namespace trigrasp::quality {

struct PoolEntry {
    std::array<int, 3> samples{};
    std::array<Vec3, 3> positions;
    double value = 0.0;
};

class GraspPool {
public:
    /// CAPACITY entries at most, none two within SPREAD; entries below
    /// KEEPFRACTION of the best do not count.
    GraspPool(int capacity, double spread, double keepFraction);

    /// Offers a triple with its value; keeps it when it beats the threshold
    /// and every entry it is within the spread of (those it replaces).
    void offer(const PoolEntry& e);
    /// What a triple must exceed to be worth evaluating: the largest of the
    /// force-closure tolerance, KEEPFRACTION of the best, and the worst entry
    /// once the pool is full.
    double threshold() const { return threshold_.load(std::memory_order_relaxed); }
    /// The entries, best first.
    std::vector<PoolEntry> sorted() const;

private:
    void updateThreshold();

    int capacity_;
    double spread_, keepFraction_;
    mutable std::mutex mutex_;
    std::vector<PoolEntry> entries_;
    double best_ = 0.0;
    std::atomic<double> threshold_;
};

}  // namespace trigrasp::quality
