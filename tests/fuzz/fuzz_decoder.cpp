// libFuzzer target: any byte stream through the streaming decoder, in two
// chunkings that must agree; every valid frame re-encodes to a frame that
// decodes to the same message.
#include "hw/codec/FrameDecoder.h"

#include <cstdint>
#include <cstdlib>
#include <cstring>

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

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const Run whole = feedAll(data, size, size ? size : 1, true);
    const Run bytewise = feedAll(data, size, 1, false);
    if (whole.frames != bytewise.frames || whole.bad != bytewise.bad) std::abort();
    return 0;
}
