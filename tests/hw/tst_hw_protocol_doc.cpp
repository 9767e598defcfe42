// docs/protocol.md shows frames in hex for firmware authors; each example is
// checked here against the codec, so the page cannot drift from the code.
// An example is a line "<!-- frame: NAME -->" followed by a ``` block of hex.
#include <QFile>
#include <QMap>
#include <QRegularExpression>
#include <QTest>
#include <cmath>
#include <limits>

#include "hw/codec/Wire.h"

using namespace trigrasp::hw;

namespace {

QString hex(const Message& m, std::uint16_t seq) {
    std::uint8_t buf[kMaxWireFrame];
    const std::size_t n = encodeFrame(m, seq, buf);
    QStringList bytes;
    for (std::size_t i = 0; i < n; ++i) bytes << QString("%1").arg(buf[i], 2, 16, QLatin1Char('0'));
    return bytes.join(' ');
}

const Floats9 kTips{0.03f, 0.0f, 0.05f, -0.015f, 0.025f, 0.05f, -0.015f, -0.025f, 0.05f};
const Floats9 kForces{-1.0f, 0.0f, 0.5f, 0.5f, -0.866f, 0.5f, 0.5f, 0.866f, 0.5f};

QMap<QString, QString> examples() {
    Command c;
    c.tUs = 1000000;
    c.tipsM = kTips;
    c.forcesN = kForces;
    c.flags = kFlagFeasible;
    Telemetry t;
    t.tUs = 2000;
    t.tipsM = kTips;
    t.forcesN.fill(std::numeric_limits<float>::quiet_NaN());
    t.status = 0;
    return {
        {"heartbeat", hex(makeHeartbeat(), 0)},
        {"hello", hex(makeHello(100), 0)},
        {"ack", hex(makeAck(0), 41)},
        {"hello-ack", hex(makeHelloAck({10.f, 10.f, 10.f}, "hand", 4), 0)},
        {"command", hex(makeCommand(c), 5)},
        {"telemetry", hex(makeTelemetry(t), 7)},
        {"estop", hex(makeEstop(), 6)},
        {"error", hex(makeError(1, "bad", 3), 9)},
    };
}

}  // namespace

class TestProtocolDoc : public QObject {
    Q_OBJECT
private slots:
    void hexExamplesMatchTheCodec() {
        QFile f(TRIGRASP_SOURCE_DIR "/docs/protocol.md");
        QVERIFY2(f.open(QIODevice::ReadOnly), "docs/protocol.md is missing");
        const QString doc = QString::fromUtf8(f.readAll());
        const QRegularExpression block(
            "<!-- frame: ([a-z-]+) -->\\s*```[a-z]*\\n([0-9a-f \\n]+)```");
        const auto want = examples();
        QStringList seen;
        for (auto it = block.globalMatch(doc); it.hasNext();) {
            const auto m = it.next();
            const QString name = m.captured(1);
            const QString got = m.captured(2).simplified();
            QVERIFY2(want.contains(name), qPrintable("unknown example " + name));
            QVERIFY2(got == want[name],
                     qPrintable(QString("example %1: the page says\n%2\nthe codec writes\n%3")
                                    .arg(name, got, want[name])));
            seen << name;
        }
        QString missing;
        for (const QString& name : want.keys())
            if (!seen.contains(name))
                missing += QString("\n<!-- frame: %1 -->\n%2").arg(name, want[name]);
        QVERIFY2(missing.isEmpty(), qPrintable("docs/protocol.md lacks examples:" + missing));
    }
};

QTEST_APPLESS_MAIN(TestProtocolDoc)
#include "tst_hw_protocol_doc.moc"
