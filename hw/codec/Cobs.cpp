#include "hw/codec/Cobs.h"

#include <cassert>

namespace trigrasp::hw {

std::size_t cobsEncode(const std::uint8_t* in, std::size_t n, std::uint8_t* out) {
    assert(n <= kMaxPayload);
    std::size_t codeAt = 0;
    std::size_t o = 1;
    std::uint8_t code = 1;
    for (std::size_t i = 0; i < n; ++i) {
        if (in[i] == 0) {
            out[codeAt] = code;
            codeAt = o++;
            code = 1;
            continue;
        }
        out[o++] = in[i];
        ++code;
        // A full block ends here; only open a new one when more input follows
        // (canonical form: no empty final block).
        if (code == 0xFF && i + 1 < n) {
            out[codeAt] = code;
            codeAt = o++;
            code = 1;
        }
    }
    out[codeAt] = code;
    return o;
}

CobsResult cobsDecode(const std::uint8_t* in, std::size_t n, std::uint8_t* out,
                      std::size_t& outLen) {
    outLen = 0;
    std::size_t i = 0;
    while (i < n) {
        const std::uint8_t code = in[i++];
        if (code == 0) return CobsResult::BadCode;
        const std::size_t run = code - 1u;
        if (run > n - i) return CobsResult::BadCode;
        if (outLen + run > kMaxPayload) return CobsResult::TooLong;
        for (std::size_t k = 0; k < run; ++k) {
            if (in[i] == 0) return CobsResult::BadCode;
            out[outLen++] = in[i++];
        }
        // A block shorter than 0xFF stands for a zero, except the last one.
        if (code != 0xFF && i < n) {
            if (outLen + 1 > kMaxPayload) return CobsResult::TooLong;
            out[outLen++] = 0;
        }
    }
    return CobsResult::Ok;
}

}  // namespace trigrasp::hw
