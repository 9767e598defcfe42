#include "hw/codec/Wire.h"

#include <cstring>
#include <type_traits>

#include "hw/codec/Crc16.h"

namespace trigrasp::hw {
namespace {

class Writer {
public:
    explicit Writer(std::uint8_t* out) : out_(out) {}
    void u8(std::uint8_t v) { out_[n_++] = v; }
    void u16(std::uint16_t v) {
        u8(static_cast<std::uint8_t>(v & 0xFF));
        u8(static_cast<std::uint8_t>(v >> 8));
    }
    void u32(std::uint32_t v) {
        for (int i = 0; i < 4; ++i) u8(static_cast<std::uint8_t>(v >> (8 * i)));
    }
    void f32(float f) {
        std::uint32_t v;
        std::memcpy(&v, &f, 4);
        u32(v);
    }
    template <std::size_t N>
    void floats(const std::array<float, N>& a) {
        for (float f : a) f32(f);
    }
    void bytes(const char* p, std::size_t len) {
        std::memcpy(out_ + n_, p, len);
        n_ += len;
    }
    std::size_t size() const { return n_; }

private:
    std::uint8_t* out_;
    std::size_t n_ = 0;
};

class Reader {
public:
    Reader(const std::uint8_t* in) : in_(in) {}
    std::uint8_t u8() { return in_[n_++]; }
    std::uint16_t u16() {
        const std::uint16_t lo = u8();
        return static_cast<std::uint16_t>(lo | (u8() << 8));
    }
    std::uint32_t u32() {
        std::uint32_t v = 0;
        for (int i = 0; i < 4; ++i) v |= static_cast<std::uint32_t>(u8()) << (8 * i);
        return v;
    }
    float f32() {
        const std::uint32_t v = u32();
        float f;
        std::memcpy(&f, &v, 4);
        return f;
    }
    template <std::size_t N>
    void floats(std::array<float, N>& a) {
        for (float& f : a) f = f32();
    }
    void bytes(char* p, std::size_t len) {
        std::memcpy(p, in_ + n_, len);
        n_ += len;
    }

private:
    const std::uint8_t* in_;
    std::size_t n_ = 0;
};

void writeBody(Writer& w, const Message& m) {
    switch (m.type) {
        case MsgType::Heartbeat:
        case MsgType::Estop:
            break;
        case MsgType::Hello: {
            const auto& h = std::get<Hello>(m.body);
            w.u8(h.version);
            w.u16(h.rateHz);
            break;
        }
        case MsgType::Command: {
            const auto& c = std::get<Command>(m.body);
            w.u32(c.tUs);
            w.floats(c.tipsM);
            w.floats(c.forcesN);
            w.u8(c.flags);
            break;
        }
        case MsgType::Telemetry: {
            const auto& t = std::get<Telemetry>(m.body);
            w.u32(t.tUs);
            w.floats(t.tipsM);
            w.floats(t.forcesN);
            w.u8(t.status);
            break;
        }
        case MsgType::HelloAck: {
            const auto& a = std::get<HelloAck>(m.body);
            w.u8(a.version);
            w.u8(a.fingers);
            w.floats(a.maxForceN);
            w.u8(a.nameLen);
            w.bytes(a.name.data(), a.nameLen);
            break;
        }
        case MsgType::Ack:
            w.u16(std::get<Ack>(m.body).ackedSeq);
            break;
        case MsgType::Error: {
            const auto& e = std::get<ErrorMsg>(m.body);
            w.u8(e.code);
            w.u8(e.textLen);
            w.bytes(e.text.data(), e.textLen);
            break;
        }
    }
}

// Reads a body of exactly bodyLen bytes; BadLength when its length fields disagree.
DecodeError readBody(Reader& r, MsgType type, std::size_t bodyLen, Message& m) {
    switch (type) {
        case MsgType::Heartbeat:
        case MsgType::Estop:
            m.body = Empty{};
            break;
        case MsgType::Hello: {
            Hello h;
            h.version = r.u8();
            h.rateHz = r.u16();
            m.body = h;
            break;
        }
        case MsgType::Command: {
            Command c;
            c.tUs = r.u32();
            r.floats(c.tipsM);
            r.floats(c.forcesN);
            c.flags = r.u8();
            m.body = c;
            break;
        }
        case MsgType::Telemetry: {
            Telemetry t;
            t.tUs = r.u32();
            r.floats(t.tipsM);
            r.floats(t.forcesN);
            t.status = r.u8();
            m.body = t;
            break;
        }
        case MsgType::HelloAck: {
            auto& a = m.body.emplace<HelloAck>();
            a.version = r.u8();
            a.fingers = r.u8();
            r.floats(a.maxForceN);
            a.nameLen = r.u8();
            if (a.nameLen > kMaxHandName || bodyLen != 15u + a.nameLen)
                return DecodeError::BadLength;
            r.bytes(a.name.data(), a.nameLen);
            break;
        }
        case MsgType::Ack:
            m.body = Ack{r.u16()};
            break;
        case MsgType::Error: {
            auto& e = m.body.emplace<ErrorMsg>();
            e.code = r.u8();
            e.textLen = r.u8();
            if (e.textLen > kMaxErrorText || bodyLen != 2u + e.textLen)
                return DecodeError::BadLength;
            r.bytes(e.text.data(), e.textLen);
            break;
        }
    }
    return DecodeError::None;
}

bool hasLengthField(MsgType t) { return t == MsgType::HelloAck || t == MsgType::Error; }

}  // namespace

const char* decodeErrorName(DecodeError e) {
    switch (e) {
        case DecodeError::None:
            return "none";
        case DecodeError::BadCobs:
            return "bad COBS code";
        case DecodeError::TooLong:
            return "payload longer than 254 bytes";
        case DecodeError::TooShort:
            return "payload shorter than 5 bytes";
        case DecodeError::BadCrc:
            return "CRC mismatch";
        case DecodeError::UnknownType:
            return "unknown type";
        case DecodeError::BadLength:
            return "body length does not match its type";
    }
    return "unknown error";
}

std::size_t encodePayload(const Message& m, std::uint16_t seq, std::uint8_t* out) {
    Writer w(out);
    w.u8(static_cast<std::uint8_t>(m.type));
    w.u16(seq);
    writeBody(w, m);
    const std::uint16_t crc = crc16CcittFalse(out, w.size());
    w.u16(crc);
    return w.size();
}

DecodeError decodePayload(const std::uint8_t* payload, std::size_t n, Message& out) {
    if (n > kMaxPayload) return DecodeError::TooLong;
    if (n < kPayloadOverhead) return DecodeError::TooShort;
    const std::uint16_t sent = static_cast<std::uint16_t>(payload[n - 2] | (payload[n - 1] << 8));
    if (crc16CcittFalse(payload, n - 2) != sent) return DecodeError::BadCrc;
    const int fixed = fixedBodyLength(payload[0]);
    if (fixed < 0) return DecodeError::UnknownType;
    const auto type = static_cast<MsgType>(payload[0]);
    const std::size_t bodyLen = n - kPayloadOverhead;
    if (hasLengthField(type) ? bodyLen < static_cast<std::size_t>(fixed)
                             : bodyLen != static_cast<std::size_t>(fixed))
        return DecodeError::BadLength;
    Reader r(payload + 1);
    out.type = type;
    out.seq = r.u16();
    return readBody(r, type, bodyLen, out);
}

std::size_t encodeFrame(const Message& m, std::uint16_t seq, std::uint8_t* out) {
    std::uint8_t payload[kMaxPayload];
    const std::size_t n = encodePayload(m, seq, payload);
    const std::size_t e = cobsEncode(payload, n, out);
    out[e] = 0;
    return e + 1;
}

DecodeError decodeFrame(const std::uint8_t* encoded, std::size_t n, Message& out) {
    std::uint8_t payload[kMaxPayload];
    std::size_t len = 0;
    switch (cobsDecode(encoded, n, payload, len)) {
        case CobsResult::BadCode:
            return DecodeError::BadCobs;
        case CobsResult::TooLong:
            return DecodeError::TooLong;
        case CobsResult::Ok:
            break;
    }
    return decodePayload(payload, len, out);
}

}  // namespace trigrasp::hw
