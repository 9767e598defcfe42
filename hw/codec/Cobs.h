// Consistent-overhead byte stuffing (Cheshire and Baker) for payloads of at
// most kMaxPayload bytes. The encoder is canonical (no empty final block after
// a 0xFF block at the end); the decoder accepts both forms.
#pragma once

#include <cstddef>
#include <cstdint>

namespace trigrasp::hw {

constexpr std::size_t kMaxPayload = 254;
/// Longest encoding the decoder accepts: 0xFF block, 254 bytes, empty final block.
constexpr std::size_t kMaxEncoded = kMaxPayload + 2;
/// Longest frame an encoder writes: canonical encoding plus the 0x00 delimiter.
constexpr std::size_t kMaxWireFrame = kMaxPayload + 2;

/// Encodes n <= kMaxPayload bytes into out (room for n + 1), returns the
/// encoded length. No delimiter is written.
std::size_t cobsEncode(const std::uint8_t* in, std::size_t n, std::uint8_t* out);

enum class CobsResult { Ok, BadCode, TooLong };

/// Decodes n encoded bytes (no delimiter) into out (room for kMaxPayload).
/// BadCode: a zero byte or a block running past the end; TooLong: more than
/// kMaxPayload decoded bytes.
CobsResult cobsDecode(const std::uint8_t* in, std::size_t n, std::uint8_t* out,
                      std::size_t& outLen);

}  // namespace trigrasp::hw
