#include "hw/codec/FrameDecoder.h"

namespace trigrasp::hw {

std::size_t FrameDecoder::feed(const std::uint8_t* data, std::size_t n) {
    hasFrame_ = false;
    for (std::size_t i = 0; i < n; ++i) {
        const std::uint8_t b = data[i];
        if (b != 0) {
            if (length_ < buffer_.size())
                buffer_[length_++] = b;
            else
                overflow_ = true;
            continue;
        }
        finishFrame();
        if (hasFrame_) return i + 1;
    }
    return n;
}

void FrameDecoder::finishFrame() {
    const std::size_t len = length_;
    const bool overflow = overflow_;
    length_ = 0;
    overflow_ = false;
    if (overflow) {
        ++stats_.oversize;
        lastError_ = DecodeError::TooLong;
        return;
    }
    if (len == 0) return;  // empty frames are ignored
    lastError_ = decodeFrame(buffer_.data(), len, message_);
    switch (lastError_) {
        case DecodeError::None:
            ++stats_.frames;
            hasFrame_ = true;
            break;
        case DecodeError::BadCobs:
            ++stats_.badCobs;
            break;
        case DecodeError::BadCrc:
            ++stats_.badCrc;
            break;
        case DecodeError::UnknownType:
            ++stats_.unknownType;
            break;
        case DecodeError::TooLong:
        case DecodeError::TooShort:
        case DecodeError::BadLength:
            ++stats_.badLength;
            break;
    }
}

}  // namespace trigrasp::hw
