// The time each frame of a benchmark's loop took, in microseconds, and the
// median and 99th percentile the benchmark reports as its counters
// (median_us, p99_us). Room for 2^N frames is made before the loop, so that
// taking a time allocates nothing.
#pragma once

#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <vector>

class FrameTimes {
public:
    explicit FrameTimes(int log2Capacity = 20) { us_.reserve(std::size_t(1) << log2Capacity); }
    void add(double us) { us_.push_back(us); }
    /// The time since T0.
    void addSince(std::chrono::steady_clock::time_point t0) {
        add(std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0)
                .count());
    }
    bool empty() const { return us_.empty(); }
    void report(benchmark::State& state) {
        std::sort(us_.begin(), us_.end());
        state.counters["median_us"] = us_[us_.size() / 2];
        state.counters["p99_us"] = us_[us_.size() * 99 / 100];
    }

private:
    std::vector<double> us_;
};
