// CRC-16/CCITT-FALSE (poly 0x1021, init 0xFFFF, no reflection, no final xor),
// the frame check of the hand link. Check value: "123456789" -> 0x29B1.
#pragma once

#include <cstddef>
#include <cstdint>

namespace trigrasp::hw {

constexpr std::uint16_t kCrcInit = 0xFFFF;

/// CRC over n bytes, continuing from crc (kCrcInit for a fresh computation).
std::uint16_t crc16CcittFalse(const std::uint8_t* data, std::size_t n,
                              std::uint16_t crc = kCrcInit);

}  // namespace trigrasp::hw
