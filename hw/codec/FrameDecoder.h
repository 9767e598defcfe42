// Streaming receiver: splits any byte stream at 0x00, decodes each frame and
// counts what it drops. Fixed buffers; survives arbitrary input.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

#include "hw/codec/Wire.h"

namespace trigrasp::hw {

struct DecoderStats {
    std::uint64_t frames = 0;  ///< valid frames
    std::uint64_t badCobs = 0;
    std::uint64_t badCrc = 0;
    std::uint64_t unknownType = 0;
    std::uint64_t badLength = 0;  ///< wrong body length, too short or too long
    std::uint64_t oversize = 0;   ///< more than kMaxEncoded bytes before a delimiter
    std::uint64_t badFrames() const {
        return badCobs + badCrc + unknownType + badLength + oversize;
    }
};

class FrameDecoder {
public:
    /// Consumes bytes up to and including the delimiter of the next valid
    /// frame (then hasFrame() is true and frame() holds it) or all of them.
    /// Returns the number of bytes consumed.
    std::size_t feed(const std::uint8_t* data, std::size_t n);

    bool hasFrame() const { return hasFrame_; }
    const Message& frame() const { return message_; }
    DecodeError lastError() const { return lastError_; }
    const DecoderStats& stats() const { return stats_; }
    void resetStats() { stats_ = {}; }

private:
    void finishFrame();

    std::array<std::uint8_t, kMaxEncoded> buffer_{};
    std::size_t length_ = 0;
    bool overflow_ = false;
    bool hasFrame_ = false;
    DecodeError lastError_ = DecodeError::None;
    Message message_;
    DecoderStats stats_;
};

}  // namespace trigrasp::hw
