// Counters and latency of one host link, as shown to the user.
#pragma once

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>

namespace trigrasp::hw {

/// The last kSize samples; median without allocating.
class LatencyWindow {
public:
    static constexpr std::size_t kSize = 512;
    void add(double us) {
        samples_[next_] = us;
        next_ = (next_ + 1) % kSize;
        count_ = std::min(count_ + 1, kSize);
        max_ = std::max(max_, us);
    }
    std::size_t count() const { return count_; }
    double max() const { return max_; }
    double median() const {
        if (count_ == 0) return 0.0;
        std::array<double, kSize> copy = samples_;
        auto mid = copy.begin() + static_cast<std::ptrdiff_t>(count_ / 2);
        std::nth_element(copy.begin(), mid, copy.begin() + static_cast<std::ptrdiff_t>(count_));
        return *mid;
    }
    void clear() { *this = LatencyWindow{}; }

private:
    std::array<double, kSize> samples_{};
    std::size_t next_ = 0, count_ = 0;
    double max_ = 0.0;
};

struct LinkStats {
    std::uint64_t framesSent = 0;
    std::uint64_t commandsSent = 0;
    std::uint64_t heartbeatsSent = 0;
    std::uint64_t hellosSent = 0;
    std::uint64_t estopsSent = 0;
    std::uint64_t framesReceived = 0;  ///< valid frames from the hand
    std::uint64_t telemetryReceived = 0;
    std::uint64_t telemetryRefused = 0;  ///< non-finite fingertips: not used, not passed on
    std::uint64_t lost = 0;              ///< seq gaps in the hand's frames
    std::uint64_t crcErrors = 0;
    std::uint64_t badFrames = 0;         ///< every dropped frame, CRC errors included
    std::uint64_t commandsWithheld = 0;  ///< solutions not sent (infeasible, over limit)
    std::uint64_t commandsSkipped =
        0;  ///< COMMANDs due while the previous frame had not left the host
    std::uint64_t reconnects = 0;
    std::uint64_t handWatchdogTrips =
        0;                       ///< TELEMETRY status bit1 rising: the hand's watchdog relaxed it
    LatencyWindow processingUs;  ///< per COMMAND with forces: its TELEMETRY received -> it written
};

}  // namespace trigrasp::hw
