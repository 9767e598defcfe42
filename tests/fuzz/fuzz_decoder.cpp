// libFuzzer target: any byte stream through the streaming decoder, in two
// chunkings that must agree; every valid frame re-encodes to a frame that
// decodes to the same message. Random bytes almost never carry a right
// CRC, so the input is also taken as a payload with its CRC made right:
// that reaches the type and length checks and the message parsers, and a
// payload they accept must come back unchanged through a wire frame.
#include <cstdint>
#include <cstdlib>
#include <cstring>

#include "hw/codec/Crc16.h"
#include "hw/codec/FrameDecoder.h"
#include "hw/codec/Wire.h"

using namespace trigrasp::hw;

namespace {

struct Run {
    std::uint64_t frames = 0;
    std::uint64_t bad = 0;
};

void checkReencode(const Message& m) {
    std::uint8_t wire[kMaxWireFrame];
    const std::size_t n = encodeFrame(m, m.seq, wire);
    if (n > kMaxWireFrame || wire[n - 1] != 0) std::abort();
    Message back;
    if (decodeFrame(wire, n - 1, back) != DecodeError::None) std::abort();
    std::uint8_t again[kMaxWireFrame];
    if (encodeFrame(back, back.seq, again) != n || std::memcmp(wire, again, n) != 0) std::abort();
}

Run feedAll(const std::uint8_t* data, std::size_t size, std::size_t chunk, bool reencode) {
    FrameDecoder d;
    Run r;
    for (std::size_t at = 0; at < size; at += chunk) {
        const std::uint8_t* p = data + at;
        std::size_t left = size - at < chunk ? size - at : chunk;
        while (left > 0) {
            const std::size_t used = d.feed(p, left);
            if (used == 0 || used > left) std::abort();
            p += used;
            left -= used;
            if (d.hasFrame() && reencode) checkReencode(d.frame());
        }
    }
    r.frames = d.stats().frames;
    r.bad = d.stats().badFrames();
    return r;
}

// data as a payload (type, seq, body) with a correct CRC appended.
void checkPayloadWithCrc(const std::uint8_t* data, std::size_t size) {
    if (size + 2 < kPayloadOverhead || size + 2 > kMaxPayload) return;
    std::uint8_t payload[kMaxPayload];
    std::memcpy(payload, data, size);
    const std::uint16_t crc = crc16CcittFalse(payload, size);
    payload[size] = std::uint8_t(crc & 0xff);  // little-endian, as the wire
    payload[size + 1] = std::uint8_t(crc >> 8);
    const std::size_t n = size + 2;
    Message m;
    const DecodeError e = decodePayload(payload, n, m);
    if (e == DecodeError::BadCrc || e == DecodeError::TooShort)
        std::abort();  // the CRC is right, the length enough
    if (e != DecodeError::None) return;
    // An accepted payload is the canonical encoding of its message.
    std::uint8_t again[kMaxPayload];
    if (encodePayload(m, m.seq, again) != n || std::memcmp(payload, again, n) != 0) std::abort();
    // and it comes through the streaming decoder as one good frame
    std::uint8_t wire[kMaxWireFrame];
    const std::size_t w = cobsEncode(payload, n, wire);
    wire[w] = 0;
    FrameDecoder d;
    std::size_t used = 0;
    bool got = false;
    while (used < w + 1) {
        const std::size_t step = d.feed(wire + used, w + 1 - used);
        if (step == 0 || step > w + 1 - used)
            std::abort();  // as in feedAll: progress, within the input
        used += step;
        got |= d.hasFrame();
    }
    if (!got || d.stats().frames != 1 || d.stats().badFrames() != 0) std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const Run whole = feedAll(data, size, size ? size : 1, true);
    const Run bytewise = feedAll(data, size, 1, false);
    if (whole.frames != bytewise.frames || whole.bad != bytewise.bad) std::abort();
    checkPayloadWithCrc(data, size);
    return 0;
}
