// The streaming decoder resynchronises after garbage, counts every dropped
// frame by reason, and the seq rules count gaps and restarts.
#include <QTest>
#include <random>
#include <vector>

#include "hw/codec/FrameDecoder.h"
#include "hw/codec/SeqTracker.h"
#include "hw/codec/Throughput.h"

using namespace trigrasp::hw;

namespace {

using Bytes = std::vector<std::uint8_t>;

void append(Bytes& s, const Message& m, std::uint16_t seq) {
    std::uint8_t buf[kMaxWireFrame];
    const std::size_t n = encodeFrame(m, seq, buf);
    s.insert(s.end(), buf, buf + n);
}

// Feeds the stream in chunks of `chunk` bytes; returns the seqs of the frames.
std::vector<std::uint16_t> run(FrameDecoder& d, const Bytes& s, std::size_t chunk) {
    std::vector<std::uint16_t> seqs;
    for (std::size_t at = 0; at < s.size(); at += chunk) {
        const std::uint8_t* p = s.data() + at;
        std::size_t left = std::min(chunk, s.size() - at);
        while (left > 0) {
            const std::size_t used = d.feed(p, left);
            p += used;
            left -= used;
            if (d.hasFrame()) seqs.push_back(d.frame().seq);
        }
    }
    return seqs;
}

}  // namespace

class TestStreamDecoder : public QObject {
    Q_OBJECT
private slots:
    void splitsAnyChunking() {
        Bytes s;
        for (std::uint16_t i = 0; i < 20; ++i)
            append(s, i % 2 ? makeHeartbeat() : makeTelemetry({}), i);
        for (std::size_t chunk : {std::size_t(1), std::size_t(7), std::size_t(84), s.size()}) {
            FrameDecoder d;
            const auto seqs = run(d, s, chunk);
            QCOMPARE(seqs.size(), std::size_t(20));
            QCOMPARE(seqs.back(), std::uint16_t(19));
            QCOMPARE(d.stats().badFrames(), std::uint64_t(0));
        }
    }
    void resynchronisesAfterGarbage() {
        Bytes s{0x13, 0x37, 0xFF, 0x42};  // garbage merges with what follows up to the next 0x00
        append(s, makeHeartbeat(), 0);    // so this frame is lost with it
        append(s, makeHeartbeat(), 1);
        s.insert(s.end(), {0x00, 0x00, 0x00});  // empty frames are ignored
        s.insert(s.end(), {0x05, 0x11, 0x00});  // bad COBS code
        append(s, makeHeartbeat(), 2);
        FrameDecoder d;
        const auto seqs = run(d, s, 3);
        QCOMPARE(seqs, (std::vector<std::uint16_t>{1, 2}));
        QCOMPARE(d.stats().badCobs + d.stats().badCrc, std::uint64_t(2));
        QCOMPARE(d.stats().badFrames(), std::uint64_t(2));
    }
    void countsCorruptedFrames() {
        Bytes s;
        for (std::uint16_t i = 0; i < 10; ++i) append(s, makeCommand({}), i);
        s[84 * 3 + 20] ^= 0x40;  // one byte flipped inside frame 3
        FrameDecoder d;
        const auto seqs = run(d, s, 64);
        QCOMPARE(seqs.size(), std::size_t(9));
        QCOMPARE(d.stats().badFrames(), std::uint64_t(1));
        QCOMPARE(d.stats().frames, std::uint64_t(9));
    }
    void dropsOversizeRun() {
        Bytes s(1000, 0x55);
        s.push_back(0);
        append(s, makeEstop(), 4);
        FrameDecoder d;
        const auto seqs = run(d, s, 100);
        QCOMPARE(seqs, (std::vector<std::uint16_t>{4}));
        QCOMPARE(d.stats().oversize, std::uint64_t(1));
    }
    void survivesRandomBytes() {
        std::mt19937 rng(7);
        Bytes s;
        std::uniform_int_distribution<int> byte(0, 255);
        for (int block = 0; block < 200; ++block) {
            for (int i = 0; i < 30; ++i) s.push_back(static_cast<std::uint8_t>(byte(rng)));
            s.push_back(0);
            append(s, makeTelemetry({}), static_cast<std::uint16_t>(block));
        }
        FrameDecoder d;
        const auto seqs = run(d, s, 17);
        QCOMPARE(seqs.size(),
                 std::size_t(200));  // every valid frame after a delimiter comes through
    }
    void seqGapsAndRestarts() {
        SeqTracker t;
        QCOMPARE(t.observe(10), 0u);
        QCOMPARE(t.observe(11), 0u);
        QCOMPARE(t.observe(14), 2u);
        QCOMPARE(t.observe(0), 0u);  // a jump of 65522 forward is a restart
        QCOMPARE(t.restarts(), std::uint64_t(1));
        QCOMPARE(t.observe(65535 - 0), 0u);  // backwards by one: restart too
        QCOMPARE(t.observe(1), 1u);          // 65535 -> 0 -> 1: wraps, seq 0 lost
        QCOMPARE(t.lost(), std::uint64_t(3));
        t.reset();
        QCOMPARE(t.observe(500), 0u);
        QCOMPARE(t.observe(500 + 32767), 32766u);
    }
    void rateFromBaud() {
        QCOMPARE(maxStreamRateHz(115200), 137);
        QCOMPARE(maxStreamRateHz(1000000), 1190);
        QCOMPARE(chooseRate(500, 115200).rateHz, 137);
        QVERIFY(chooseRate(500, 115200).capped);
        QCOMPARE(chooseRate(100, 115200).rateHz, 100);
        QVERIFY(!chooseRate(100, 115200).capped);
    }
};

QTEST_APPLESS_MAIN(TestStreamDecoder)
#include "tst_hw_stream.moc"
