// Receiver side of the seq rules: a forward gap below 32768 counts as lost
// frames, a larger jump (or a repeat) as a restart of the sender's count.
#pragma once

#include <cstdint>

namespace trigrasp::hw {

class SeqTracker {
public:
    /// Forget the previous seq (after HELLO or HELLO_ACK).
    void reset() { started_ = false; }

    /// Returns the number of frames lost before this one.
    std::uint32_t observe(std::uint16_t seq) {
        std::uint32_t lostNow = 0;
        if (started_) {
            const std::uint16_t gap = static_cast<std::uint16_t>(seq - next_);
            if (gap < 32768u)
                lostNow = gap;
            else
                ++restarts_;
        }
        started_ = true;
        next_ = static_cast<std::uint16_t>(seq + 1);
        lost_ += lostNow;
        return lostNow;
    }

    std::uint64_t lost() const { return lost_; }
    std::uint64_t restarts() const { return restarts_; }

private:
    bool started_ = false;
    std::uint16_t next_ = 0;
    std::uint64_t lost_ = 0;
    std::uint64_t restarts_ = 0;
};

/// Sender side: the seq of the next frame, reset to 0 at HELLO / HELLO_ACK.
class SeqCounter {
public:
    void reset() { next_ = 0; }
    std::uint16_t take() { return next_++; }
    std::uint16_t peek() const { return next_; }

private:
    std::uint16_t next_ = 0;
};

}  // namespace trigrasp::hw
