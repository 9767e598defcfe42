// Payload layout (type, seq, body, crc; little-endian) and whole wire frames
// (COBS of the payload, then 0x00).
#pragma once

#include <cstddef>
#include <cstdint>

#include "hw/codec/Cobs.h"
#include "hw/codec/Messages.h"

namespace trigrasp::hw {

/// type + seq + crc around the body.
constexpr std::size_t kPayloadOverhead = 5;
/// A COMMAND or TELEMETRY frame: 82 payload bytes, 84 on the wire.
constexpr std::size_t kStreamPayloadBytes = 82;
constexpr std::size_t kStreamWireBytes = 84;

enum class DecodeError {
    None,
    BadCobs,   ///< zero or overrunning COBS code
    TooLong,   ///< more than 254 payload bytes
    TooShort,  ///< fewer than type + seq + crc
    BadCrc,
    UnknownType,
    BadLength,  ///< body length is not the one its type defines
};

const char* decodeErrorName(DecodeError e);

/// Writes type, seq, body and crc into out (room for kMaxPayload); returns the length.
std::size_t encodePayload(const Message& m, std::uint16_t seq, std::uint8_t* out);

/// Parses a decoded payload; on error out is unspecified.
DecodeError decodePayload(const std::uint8_t* payload, std::size_t n, Message& out);

/// COBS(payload) 0x00 into out (room for kMaxWireFrame); returns the wire length.
std::size_t encodeFrame(const Message& m, std::uint16_t seq, std::uint8_t* out);

/// Decodes one frame without its delimiter (COBS, then the payload).
DecodeError decodeFrame(const std::uint8_t* encoded, std::size_t n, Message& out);

}  // namespace trigrasp::hw
