// Known vectors and round trips of the wire codec; every malformed payload
// is rejected with the right reason.
#include <QTest>
#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

#include "hw/codec/Cobs.h"
#include "hw/codec/Crc16.h"
#include "hw/codec/Wire.h"

using namespace trigrasp::hw;

namespace {

using Bytes = std::vector<std::uint8_t>;

Bytes cobs(const Bytes& in) {
    Bytes out(in.size() + 2);
    out.resize(cobsEncode(in.data(), in.size(), out.data()));
    return out;
}

Bytes uncobs(const Bytes& in, CobsResult expected = CobsResult::Ok) {
    Bytes out(kMaxPayload);
    std::size_t n = 0;
    const CobsResult r = cobsDecode(in.data(), in.size(), out.data(), n);
    if (r != expected) qWarning("cobsDecode returned %d, expected %d", int(r), int(expected));
    out.resize(r == CobsResult::Ok ? n : 0);
    return out;
}

Bytes frame(const Message& m, std::uint16_t seq) {
    Bytes out(kMaxWireFrame);
    out.resize(encodeFrame(m, seq, out.data()));
    return out;
}

Bytes payload(const Message& m, std::uint16_t seq) {
    Bytes out(kMaxPayload);
    out.resize(encodePayload(m, seq, out.data()));
    return out;
}

// A payload with a correct CRC over arbitrary type, seq and body.
Bytes rawPayload(std::uint8_t type, const Bytes& body) {
    Bytes p(3 + body.size() + 2, 0);
    p[0] = type;
    p[1] = 0x07;
    for (std::size_t i = 0; i < body.size(); ++i) p[3 + i] = body[i];
    const std::uint16_t crc = crc16CcittFalse(p.data(), 3 + body.size());
    p[p.size() - 2] = static_cast<std::uint8_t>(crc & 0xFF);
    p[p.size() - 1] = static_cast<std::uint8_t>(crc >> 8);
    return p;
}

DecodeError decode(const Bytes& p) {
    Message m;
    return decodePayload(p.data(), p.size(), m);
}

Bytes operator+(Bytes a, const Bytes& b) {
    a.insert(a.end(), b.begin(), b.end());
    return a;
}

Bytes seqBytes(std::uint8_t from, std::size_t count) {
    Bytes b(count);
    for (std::size_t i = 0; i < count; ++i) b[i] = static_cast<std::uint8_t>(from + i);
    return b;
}

Command sampleCommand() {
    Command c;
    c.tUs = 0xA1B2C3D4u;
    for (int i = 0; i < 9; ++i) {
        c.tipsM[i] = 0.01f * float(i) - 0.03f;
        c.forcesN[i] = 1.5f * float(i) - 4.0f;
    }
    c.flags = kFlagFeasible;
    return c;
}

}  // namespace

class TestCodec : public QObject {
    Q_OBJECT
private slots:
    void crcCheckValue() {
        const char* s = "123456789";
        QCOMPARE(crc16CcittFalse(reinterpret_cast<const std::uint8_t*>(s), 9),
                 std::uint16_t(0x29B1));
    }
    void crcContinues() {
        const std::uint8_t a[] = {'1', '2', '3', '4'}, b[] = {'5', '6', '7', '8', '9'};
        QCOMPARE(crc16CcittFalse(b, 5, crc16CcittFalse(a, 4)), std::uint16_t(0x29B1));
    }
    void heartbeatVector() {
        QCOMPARE(frame(makeHeartbeat(), 0), (Bytes{0x02, 0x03, 0x01, 0x03, 0xcc, 0x95, 0x00}));
    }
    void cobsExamples_data() {
        QTest::addColumn<Bytes>("raw");
        QTest::addColumn<Bytes>("encoded");
        QTest::newRow("empty") << Bytes{} << Bytes{0x01};
        QTest::newRow("zero") << Bytes{0x00} << Bytes{0x01, 0x01};
        QTest::newRow("two zeros") << Bytes{0x00, 0x00} << Bytes{0x01, 0x01, 0x01};
        QTest::newRow("inner zero")
            << Bytes{0x11, 0x22, 0x00, 0x33} << Bytes{0x03, 0x11, 0x22, 0x02, 0x33};
        QTest::newRow("no zero") << Bytes{0x11, 0x22, 0x33, 0x44}
                                 << Bytes{0x05, 0x11, 0x22, 0x33, 0x44};
        QTest::newRow("trailing zeros")
            << Bytes{0x11, 0x00, 0x00, 0x00} << Bytes{0x02, 0x11, 0x01, 0x01, 0x01};
        const Bytes b254 = seqBytes(1, 254), b253 = seqBytes(1, 253);
        QTest::newRow("254 non-zero, canonical") << b254 << (Bytes{0xFF} + b254);
        QTest::newRow("zero then 253") << (Bytes{0x00} + b253) << (Bytes{0x01, 0xFE} + b253);
        QTest::newRow("253 then zero")
            << (b253 + Bytes{0x00}) << (Bytes{0xFE} + b253 + Bytes{0x01});
    }
    void cobsExamples() {
        QFETCH(Bytes, raw);
        QFETCH(Bytes, encoded);
        QCOMPARE(cobs(raw), encoded);
        QCOMPARE(uncobs(encoded), raw);
    }
    void cobsAcceptsNonCanonical() {
        const Bytes b254 = seqBytes(1, 254);
        QCOMPARE(uncobs(Bytes{0xFF} + b254 + Bytes{0x01}), b254);
    }
    void cobsRejectsBadCodes() {
        uncobs(Bytes{0x05, 0x11, 0x22}, CobsResult::BadCode);  // block runs past the end
        uncobs(Bytes{0x03, 0x11, 0x00}, CobsResult::BadCode);  // zero inside a frame
        uncobs(Bytes{0xFF} + seqBytes(1, 254) + Bytes{0x02, 0x55}, CobsResult::TooLong);
        QVERIFY(uncobs(Bytes{0x05, 0x11, 0x22}, CobsResult::BadCode).empty());
    }
    void cobsRoundTripAllLengths() {
        for (std::size_t n = 0; n <= kMaxPayload; ++n) {
            Bytes raw(n);
            for (std::size_t i = 0; i < n; ++i)
                raw[i] = static_cast<std::uint8_t>((i * 37 + n) % 7 == 0 ? 0 : i * 13 + 1);
            const Bytes enc = cobs(raw);
            QVERIFY2(enc.size() <= n + 1, "canonical COBS adds one byte at most below 255");
            QVERIFY(std::find(enc.begin(), enc.end(), 0) == enc.end());
            QCOMPARE(uncobs(enc), raw);
        }
    }
    void roundTripCommand() {
        const Command c = sampleCommand();
        const Bytes f = frame(makeCommand(c), 0xBEEF);
        QCOMPARE(f.size(), kStreamWireBytes);
        QCOMPARE(payload(makeCommand(c), 1).size(), kStreamPayloadBytes);
        Message m;
        QCOMPARE(decodeFrame(f.data(), f.size() - 1, m), DecodeError::None);
        QCOMPARE(m.type, MsgType::Command);
        QCOMPARE(m.seq, std::uint16_t(0xBEEF));
        const auto& d = std::get<Command>(m.body);
        QCOMPARE(d.tUs, c.tUs);
        QVERIFY(d.tipsM == c.tipsM);
        QVERIFY(d.forcesN == c.forcesN);
        QCOMPARE(d.flags, c.flags);
    }
    void roundTripTelemetryKeepsNaN() {
        Telemetry t;
        t.tUs = 42;
        t.tipsM.fill(0.125f);
        t.forcesN.fill(std::numeric_limits<float>::quiet_NaN());
        t.status = kStatusRelaxed | kStatusWatchdog;
        const Bytes f = frame(makeTelemetry(t), 3);
        QCOMPARE(f.size(), kStreamWireBytes);
        Message m;
        QCOMPARE(decodeFrame(f.data(), f.size() - 1, m), DecodeError::None);
        const auto& d = std::get<Telemetry>(m.body);
        QCOMPARE(d.tUs, 42u);
        QCOMPARE(d.tipsM[8], 0.125f);
        QVERIFY(std::isnan(d.forcesN[4]));
        QCOMPARE(d.status, std::uint8_t(3));
    }
    void roundTripSmallMessages() {
        Message m;
        Bytes f = frame(makeHello(500), 0);
        QCOMPARE(decodeFrame(f.data(), f.size() - 1, m), DecodeError::None);
        QCOMPARE(std::get<Hello>(m.body).rateHz, std::uint16_t(500));
        QCOMPARE(std::get<Hello>(m.body).version, std::uint8_t(1));
        f = frame(makeAck(0x1234), 9);
        QCOMPARE(decodeFrame(f.data(), f.size() - 1, m), DecodeError::None);
        QCOMPARE(std::get<Ack>(m.body).ackedSeq, std::uint16_t(0x1234));
        f = frame(makeEstop(), 65535);
        QCOMPARE(decodeFrame(f.data(), f.size() - 1, m), DecodeError::None);
        QCOMPARE(m.type, MsgType::Estop);
        QCOMPARE(m.seq, std::uint16_t(65535));
        f = frame(makeError(7, "over force", 10), 1);
        QCOMPARE(decodeFrame(f.data(), f.size() - 1, m), DecodeError::None);
        const auto& e = std::get<ErrorMsg>(m.body);
        QCOMPARE(e.code, std::uint8_t(7));
        QCOMPARE(std::string(e.text.data(), e.textLen), std::string("over force"));
    }
    void roundTripHelloAckLongestName() {
        const std::string name(kMaxHandName, 'h');
        const Bytes p = payload(makeHelloAck({1.f, 2.f, 3.f}, name.data(), name.size()), 0);
        QCOMPARE(p.size(), kMaxPayload);
        Message m;
        QCOMPARE(decodePayload(p.data(), p.size(), m), DecodeError::None);
        const auto& a = std::get<HelloAck>(m.body);
        QCOMPARE(a.fingers, std::uint8_t(3));
        QCOMPARE(a.maxForceN[2], 3.f);
        QCOMPARE(std::string(a.name.data(), a.nameLen), name);
        const Bytes f = frame(makeHelloAck({1.f, 2.f, 3.f}, name.data(), name.size()), 0);
        QVERIFY(f.size() <= kMaxWireFrame);
        QCOMPARE(decodeFrame(f.data(), f.size() - 1, m), DecodeError::None);
    }
    void rejectsBadCrc() {
        Bytes p = payload(makeCommand(sampleCommand()), 5);
        p[10] ^= 0x01;
        QCOMPARE(decode(p), DecodeError::BadCrc);
    }
    void rejectsUnknownType() {
        QCOMPARE(decode(rawPayload(0x05, {})), DecodeError::UnknownType);
        QCOMPARE(decode(rawPayload(0x80, {})), DecodeError::UnknownType);
    }
    void rejectsShortAndLong() {
        QCOMPARE(decode(Bytes{0x03, 0x00, 0x00, 0x01}), DecodeError::TooShort);
        QCOMPARE(decode(rawPayload(0x8F, Bytes(250, 0x20))), DecodeError::TooLong);
    }
    void rejectsWrongBodyLength_data() {
        QTest::addColumn<int>("type");
        QTest::addColumn<int>("length");
        const int types[] = {0x01, 0x02, 0x03, 0x04, 0x82, 0x83};
        for (int t : types) {
            const int len = fixedBodyLength(std::uint8_t(t));
            QTest::addRow("type %02x, one more", t) << t << len + 1;
            if (len > 0) QTest::addRow("type %02x, one less", t) << t << len - 1;
        }
        QTest::addRow("HELLO_ACK without name_len") << 0x81 << 14;
        QTest::addRow("ERROR without text_len") << 0x8F << 1;
    }
    void rejectsWrongBodyLength() {
        QFETCH(int, type);
        QFETCH(int, length);
        QCOMPARE(decode(rawPayload(std::uint8_t(type), Bytes(std::size_t(length), 0x00))),
                 DecodeError::BadLength);
    }
    void rejectsLengthFieldMismatch() {
        Bytes ack(15, 0x00);
        ack[0] = 1;
        ack[1] = 3;
        ack[14] = 4;  // name_len 4, no name bytes
        QCOMPARE(decode(rawPayload(0x81, ack)), DecodeError::BadLength);
        QCOMPARE(decode(rawPayload(0x81, ack + Bytes{'a', 'b', 'c', 'd'})), DecodeError::None);
        QCOMPARE(decode(rawPayload(0x81, ack + Bytes{'a', 'b', 'c', 'd', 'e'})),
                 DecodeError::BadLength);
        Bytes big(15, 0x00);
        big[14] = 235;  // above the 234 limit, body length consistent
        QCOMPARE(decode(rawPayload(0x81, big + Bytes(235, 'x'))), DecodeError::TooLong);
        QCOMPARE(decode(rawPayload(0x8F, Bytes{1, 3, 'a', 'b'})), DecodeError::BadLength);
        QCOMPARE(decode(rawPayload(0x8F, Bytes{1, 2, 'a', 'b'})), DecodeError::None);
        Bytes err(2 + 247, 'e');  // 248 declared, 247 present; payload 254
        err[0] = 1;
        err[1] = 248;
        QCOMPARE(decode(rawPayload(0x8F, err)), DecodeError::BadLength);
    }
};

QTEST_APPLESS_MAIN(TestCodec)
#include "tst_hw_codec.moc"
