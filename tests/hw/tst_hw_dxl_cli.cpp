// trigrasp-cli teleop --backend dynamixel against trigrasp-dxlsim: the
// bundled hand's nine servos from their factory pose to the box's grasp and
// its forces, the JSON summary, the CSV log's joint columns, what the servos
// saw; and bad input refused with exit 2 and the field named.
#include <QFile>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTemporaryDir>
#include <QTest>

#include "../support/CliRun.h"
#include "ServoSetupChecks.h"
#include "SimProcess.h"

namespace {

const QString kHand = QStringLiteral(TRIGRASP_SOURCE_DIR "/assets/hands/trihand.hand.json");
const QString kScene = QStringLiteral(TRIGRASP_SOURCE_DIR "/assets/scenes/box.trigrasp.json");

using Run = trigrasp::test::CliOutput;

Run cli(const QStringList& args, int timeoutMs = 30000) {
    return trigrasp::test::runCliBytes(args, timeoutMs);
}

}  // namespace

class TestDxlCli : public QObject {
    Q_OBJECT
private slots:
    void drivesTheBundledHand() {
        QTemporaryDir dir;
        SimProcess sim("trigrasp-dxlsim");
        // The bundled hand's servos: XM430-W210 on the yaw joints (IDs 1, 4, 7), XM430-W350
        // elsewhere.
        QStringList simArgs;
        for (int id = 1; id <= 9; ++id)
            simArgs << "--servo"
                    << QString("%1:%2").arg(id).arg(id % 3 == 1 ? "XM430-W210" : "XM430-W350");
        const QString pty = sim.start(simArgs);
        QVERIFY(!pty.isEmpty());
        const QString log = dir.filePath("run.csv");
        const Run r = cli({"teleop", "--backend", "dynamixel", "--port", pty, "--baud", "1000000",
                           "--hand", kHand, "--scene", kScene, "--mode", "drive", "--rate", "100",
                           "--duration", "3", "--log", log});
        QVERIFY2(r.code == 0, r.err.constData());
        const QJsonObject s = QJsonDocument::fromJson(r.out).object();
        QCOMPARE(s.value("backend").toString(), QString("dynamixel"));
        QVERIFY2(s.value("force_frames").toDouble() > 50, r.out.constData());
        QVERIFY(s.value("reply_to_write_median_us").toDouble() < 1000.0);
        const auto c = sim.stop();
        compareSafeServoSetup(c);
        if (QTest::currentTestFailed()) return;
        QCOMPARE(c.value("torque_on_at_exit"), 0);
        QCOMPARE(c.value("sync_writes"),
                 qint64(s.value("sync_writes").toDouble()) + 2);  // + the close's two
        QFile f(log);
        QVERIFY(f.open(QIODevice::ReadOnly));
        const QByteArray header = f.readLine();
        for (const char* col :
             {"q_f1_yaw", "goal_current_f2_pitch1", "present_current_f3_pitch2", "target1_x"})
            QVERIFY2(header.contains(col), header.constData());
        int lines = 0, forceLines = 0;
        while (!f.atEnd()) {
            const QList<QByteArray> v = f.readLine().trimmed().split(',');
            QCOMPARE(v.size(), 2 + 27 + 27);
            ++lines;
            forceLines += v[1] == "1";
        }
        QCOMPARE(lines, int(s.value("sync_writes").toDouble()));
        QCOMPARE(forceLines, int(s.value("force_frames").toDouble()));
    }

    void badInputIsRefused_data() {
        QTest::addColumn<QStringList>("args");
        QTest::addColumn<QString>("message");
        QTest::newRow("no hand") << QStringList{"--port", "/dev/null", "--scene", kScene}
                                 << "--hand: missing";
        QTest::newRow("baud") << QStringList{"--port",  "/dev/null", "--hand", kHand,
                                             "--scene", kScene,      "--baud", "9600"}
                              << "--baud: expected a number in [57600, 4000000], got '9600'";
        QTest::newRow("backend") << QStringList{"--backend", "can"}
                                 << "--backend: expected trigrasp or dynamixel, got 'can'";
    }
    void badInputIsRefused() {
        QFETCH(QStringList, args);
        QFETCH(QString, message);
        QStringList all{"teleop"};
        if (!args.contains("--backend"))
            all << "--backend"
                << "dynamixel";
        const Run r = cli(all + args);
        QCOMPARE(r.code, 2);
        QVERIFY2(r.err.contains(message.toUtf8()), r.err.constData());
    }

    void unknownModelNamesTheField() {
        QTemporaryDir dir;
        QFile in(kHand);
        QVERIFY(in.open(QIODevice::ReadOnly));
        QByteArray text = in.readAll().replace("\"XM430-W210\"", "\"AX-12A\"");
        text.replace("\"trihand.urdf\"",
                     QByteArray("\"") + TRIGRASP_SOURCE_DIR "/assets/hands/trihand.urdf\"");
        const QString hand = dir.filePath("bad.hand.json");
        QFile out(hand);
        QVERIFY(out.open(QIODevice::WriteOnly));
        out.write(text);
        out.close();
        const Run r = cli({"teleop", "--backend", "dynamixel", "--port", "/dev/null", "--hand",
                           hand, "--scene", kScene});
        QCOMPARE(r.code, 2);
        QVERIFY2(r.err.contains("servos.f1_yaw.model: expected one of XM430-W350, XM430-W210, "
                                "XL430-W250, got \"AX-12A\""),
                 r.err.constData());
    }
};

QTEST_GUILESS_MAIN(TestDxlCli)
#include "tst_hw_dxl_cli.moc"
