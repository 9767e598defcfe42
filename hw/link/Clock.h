// One monotonic microsecond clock for the host side of the link.
#pragma once

#include <chrono>
#include <cstdint>

namespace trigrasp::hw {

inline std::int64_t monotonicUs() {
    return std::chrono::duration_cast<std::chrono::microseconds>(
               std::chrono::steady_clock::now().time_since_epoch())
        .count();
}

}  // namespace trigrasp::hw
