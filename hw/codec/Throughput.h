// What a serial line carries: 8N1 is 10 bits per byte on the wire; a COMMAND
// or TELEMETRY frame is 84 bytes.
#pragma once

#include "hw/codec/Wire.h"

namespace trigrasp::hw {

constexpr int kBitsPerByte = 10;

/// Highest COMMAND rate one direction of the line carries at this baud rate
/// (115200 -> 137, 1000000 -> 1190).
constexpr int maxStreamRateHz(int baud) {
    return baud <= 0 ? 0 : baud / (kBitsPerByte * static_cast<int>(kStreamWireBytes));
}

/// The rate to use and whether the request had to be lowered.
struct RateChoice {
    int rateHz = 0;
    bool capped = false;
    int maxRateHz = 0;
};

constexpr RateChoice chooseRate(int requestedHz, int baud) {
    const int cap = maxStreamRateHz(baud);
    const int capped = cap < 65535 ? cap : 65535;
    if (requestedHz > capped) return RateChoice{capped, true, cap};
    return RateChoice{requestedHz, false, cap};
}

}  // namespace trigrasp::hw
