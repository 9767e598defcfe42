#include "quality/GraspPool.h"

#include <algorithm>

#include "quality/Synthesis.h"

namespace trigrasp::quality {

GraspPool::GraspPool(int capacity, double spread, double keepFraction)
    : capacity_(capacity),
      spread_(spread),
      keepFraction_(keepFraction),
      threshold_(kForceClosureTolerance) {
    entries_.reserve(static_cast<std::size_t>(capacity) + 1);
}

void GraspPool::offer(const PoolEntry& e) {
    const std::lock_guard lock(mutex_);
    if (e.value <= threshold_.load(std::memory_order_relaxed)) return;
    // Every entry within the spread must be worse, and is replaced.
    for (const PoolEntry& p : entries_)
        if (graspDistance(p.positions, e.positions) < spread_ && p.value >= e.value) return;
    std::erase_if(entries_, [&](const PoolEntry& p) {
        return graspDistance(p.positions, e.positions) < spread_;
    });
    entries_.push_back(e);
    best_ = std::max(best_, e.value);
    std::erase_if(entries_, [&](const PoolEntry& p) { return p.value < keepFraction_ * best_; });
    if (static_cast<int>(entries_.size()) > capacity_) {
        const auto worst =
            std::min_element(entries_.begin(), entries_.end(),
                             [](const auto& a, const auto& b) { return a.value < b.value; });
        entries_.erase(worst);
    }
    updateThreshold();
}

void GraspPool::updateThreshold() {
    double t = std::max(kForceClosureTolerance, keepFraction_ * best_);
    if (static_cast<int>(entries_.size()) >= capacity_)
        t = std::max(
            t, std::min_element(entries_.begin(), entries_.end(), [](const auto& a, const auto& b) {
                   return a.value < b.value;
               })->value);
    threshold_.store(t, std::memory_order_relaxed);
}

std::vector<PoolEntry> GraspPool::sorted() const {
    const std::lock_guard lock(mutex_);
    std::vector<PoolEntry> out = entries_;
    std::sort(out.begin(), out.end(), [](const auto& a, const auto& b) {
        return a.value > b.value || (a.value == b.value && a.samples < b.samples);
    });
    return out;
}

}  // namespace trigrasp::quality
