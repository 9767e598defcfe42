// The trigrasp executable's headless behaviour, run as a separate process.
#include <QDir>
#include <QFile>
#include <QImage>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QSet>
#include <QTemporaryDir>
#include <QtTest>

#include "../support/ChildEnvironment.h"
#include "../support/ImageCompare.h"

class AppHeadlessTest : public QObject {
    Q_OBJECT
    const QString app = QStringLiteral(TRIGRASP_BINARY_DIR "/bin/trigrasp");
    const QString scene =
        QStringLiteral(TRIGRASP_SOURCE_DIR "/assets/scenes/default.trigrasp.json");

    int run(const QStringList& args, const QProcessEnvironment& env, QByteArray* err = nullptr) {
        QProcess p;
        p.setProcessEnvironment(env);
        p.start(app, args);
        if (!p.waitForFinished(60000)) return -1;
        if (err) *err = p.readAllStandardError();
        return p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -2;
    }

private slots:
    void noDisplayExplains() {
        // Under the offscreen platform with no display: a clear message and
        // status 2, not a crash.
        QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
        env.remove("DISPLAY");
        env.remove("WAYLAND_DISPLAY");
        env.insert("QT_QPA_PLATFORM", "offscreen");
        for (const QStringList& args :
             {QStringList{"--scene", scene},
              QStringList{"--scene", scene, "--screenshot", "/tmp/x.png"}}) {
            QByteArray err;
            QCOMPARE(run(args, env, &err), 2);
            QVERIFY2(err.contains("xvfb-run"), err.constData());
        }
    }

    void windowOnTheOffscreenPlatformExplains() {
        // A display, but the offscreen platform: the window's QOpenGLWidget
        // cannot be shown there (Qt segfaulted on its first paint). A clear
        // message and status 2; the windowless screenshot still works.
        if (qEnvironmentVariableIsEmpty("DISPLAY")) QSKIP("needs a display (run under xvfb-run)");
        QTemporaryDir home;
        QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
        env.insert("XDG_CONFIG_HOME", home.filePath("config"));
        env.insert("QT_QPA_PLATFORM", "offscreen");
        QByteArray err;
        QCOMPARE(run({"--scene", scene, "--screenshot-window", home.filePath("w.png"), "--size",
                      "800x600"},
                     env, &err),
                 2);
        QVERIFY2(err.contains("QT_QPA_PLATFORM=offscreen") && err.contains("xvfb-run"),
                 err.constData());
        QCOMPARE(
            run({"--scene", scene, "--screenshot", home.filePath("s.png"), "--size", "320x240"},
                env, &err),
            0);
        QVERIFY(!QImage(home.filePath("s.png")).isNull());
    }

    void badArgumentsRefused() {
        QByteArray err;
        QCOMPARE(run({"--size", "800by600"}, QProcessEnvironment::systemEnvironment(), &err), 2);
        QVERIFY(err.contains("WIDTHxHEIGHT"));
        QCOMPARE(run({"--frobnicate"}, QProcessEnvironment::systemEnvironment(), &err), 2);
        QVERIFY(err.contains("--frobnicate"));
    }

    // Options that exclude each other are refused, not silently dropped:
    // --screenshot with --screenshot-window wrote only the first and exited 0.
    void conflictingOptionsRefused() {
        QTemporaryDir dir;
        const auto env = QProcessEnvironment::systemEnvironment();
        QByteArray err;
        QCOMPARE(run({"--scene", scene, "--screenshot", dir.filePath("a.png"),
                      "--screenshot-window", dir.filePath("b.png")},
                     env, &err),
                 2);
        QVERIFY2(
            err.contains("expected one of --screenshot, --screenshot-window, --bench-frames and "
                         "--bench-quality-map, got 2"),
            err.constData());
        QCOMPARE(run({"--scene", scene, "--mesh", "box.stl", "--screenshot", dir.filePath("a.png")},
                     env, &err),
                 2);
        QVERIFY2(err.contains("expected --scene or --mesh, got both"), err.constData());
        QCOMPARE(run({"--scene", scene, "--scene", "other.trigrasp.json"}, env, &err), 2);
        QVERIFY2(err.contains("--scene given twice"), err.constData());
        // Every option, not only the files and jobs: the last --size silently won.
        QCOMPARE(run({"--scene", scene, "--size", "100x100", "--size", "200x200"}, env, &err), 2);
        QVERIFY2(err.contains("--size given twice: expected one, got '100x100' and '200x200'"),
                 err.constData());
        QCOMPARE(run({"--scene", scene, "--bench-frames", "2", "--bench-frames", "3"}, env, &err),
                 2);
        QVERIFY2(err.contains("--bench-frames given twice"), err.constData());
        QVERIFY(!QFile::exists(dir.filePath("a.png")) && !QFile::exists(dir.filePath("b.png")));
    }

    // The frame bench of a scene with a hand measures it without the hand
    // too, in the same run (docs/cli.md); a scene without one has no such keys.
    void frameBenchComparesWithoutTheHand() {
        if (qEnvironmentVariableIsEmpty("DISPLAY")) QSKIP("needs a display (run under xvfb-run)");
        auto bench = [&](const QString& file) {
            QProcess p;
            p.start(app, {"--scene", file, "--bench-frames", "4", "--size", "320x240"});
            const bool done = p.waitForFinished(120000);
            return std::make_pair(done && p.exitCode() == 0,
                                  QJsonDocument::fromJson(p.readAllStandardOutput()).object());
        };
        const auto [withOk, with] = bench(scene);
        QVERIFY(withOk);
        const double without = with["without_hand_median_ms"].toDouble();
        QVERIFY(without > 0.0);
        // Each of the three is printed to 3 decimals: the ratio of the printed
        // times (a millisecond or more each) is off by far less than 0.002.
        const double ratio = with["median_ms"].toDouble() / without;
        QVERIFY2(std::abs(with["hand_ratio"].toDouble() - ratio) <= 0.002 * std::max(1.0, ratio),
                 qPrintable(QString("hand_ratio %1, medians give %2")
                                .arg(with["hand_ratio"].toDouble())
                                .arg(ratio)));
        const auto [boxOk, box] =
            bench(QStringLiteral(TRIGRASP_SOURCE_DIR "/assets/scenes/box.trigrasp.json"));
        QVERIFY(boxOk);
        QVERIFY(box["median_ms"].toDouble() > 0.0);
        QVERIFY(!box.contains("hand_ratio") && !box.contains("without_hand_median_ms"));
    }

    // The quality map's frame bench (docs/cli.md): its JSON, the default
    // measure, and a measure it cannot map refused with status 2.
    void qualityMapBench() {
        if (qEnvironmentVariableIsEmpty("DISPLAY")) QSKIP("needs a display (run under xvfb-run)");
        const auto env = QProcessEnvironment::systemEnvironment();
        QProcess p;
        p.setProcessEnvironment(env);
        p.start(app, {"--scene", scene, "--bench-quality-map", "3", "--size", "320x240"});
        QVERIFY(p.waitForFinished(120000));
        QCOMPARE(p.exitCode(), 0);
        const QJsonObject o = QJsonDocument::fromJson(p.readAllStandardOutput()).object();
        QCOMPARE(o["refreshes"].toInt(), 3);
        QCOMPARE(o["samples"].toInt(), 3000);
        QCOMPARE(o["measure"].toString(), QStringLiteral("epsilon_linf"));
        QVERIFY(o["map_median_ms"].toDouble() > 0.0);
        QVERIFY(o["refreshes_per_s"].toDouble() > 0.0);
        QByteArray err;
        QCOMPARE(
            run({"--scene", scene, "--bench-quality-map", "2", "--map-measure", "holding_margin"},
                env, &err),
            2);
        QVERIFY2(err.contains("--map-measure expects epsilon_l1"), err.constData());
        QCOMPARE(run({"--scene", scene, "--map-measure", "sigma_min"}, env, &err), 2);
        QVERIFY2(err.contains("--map-measure goes with --bench-quality-map N"), err.constData());
    }

    // A mesh where no three contacts can be placed automatically (one flat
    // triangle: the rays in its plane miss) opens without contacts and says
    // why; it was refused with status 2.
    void meshWithoutAutomaticContactsOpens() {
        if (qEnvironmentVariableIsEmpty("DISPLAY")) QSKIP("needs a display (run under xvfb-run)");
        QTemporaryDir dir;
        QFile obj(dir.filePath("tri.obj"));
        QVERIFY(obj.open(QIODevice::WriteOnly));
        obj.write("v 0 0 0\nv 0.04 0 0\nv 0 0.04 0\nf 1 2 3\n");
        obj.close();
        QByteArray err;
        QCOMPARE(run({"--mesh", obj.fileName(), "--screenshot", dir.filePath("tri.png"), "--size",
                      "320x240"},
                     QProcessEnvironment::systemEnvironment(), &err),
                 0);
        QVERIFY2(err.contains("warning: no contacts were placed automatically"), err.constData());
        QVERIFY(QFile::exists(dir.filePath("tri.png")));
    }

    // A broken file named on the command line (a file manager's "Open with")
    // opens the window, which says why; it printed one line and exited 2.
    // The headless modes have nothing to show and keep status 2.
    void brokenFileOpensTheWindowWithTheError() {
        if (qEnvironmentVariableIsEmpty("DISPLAY")) QSKIP("needs a display (run under xvfb-run)");
        QTemporaryDir home;
        QProcessEnvironment env = trigrasp::test::childEnvironment(home.path());
        const QString missing = home.filePath("missing.obj");
        QByteArray err;
        QCOMPARE(run({missing, "--screenshot", home.filePath("s.png")}, env, &err), 2);
        QVERIFY2(err.contains("missing.obj"), err.constData());
        QCOMPARE(run({missing, "--bench-frames", "2"}, env, &err), 2);
        QCOMPARE(run({missing, "--screenshot-window", home.filePath("w.png"), "--size", "800x600"},
                     env, &err),
                 0);
        const QImage shot(home.filePath("w.png"));
        QVERIFY2(!shot.isNull() && shot.width() >= 800 && shot.height() >= 600, err.constData());
        QProcess window;
        window.setProcessEnvironment(env);
        window.start(app, {missing});
        QVERIFY(window.waitForStarted(10000));
        QVERIFY2(!window.waitForFinished(4000),
                 window.readAllStandardError().constData());  // still open
        window.kill();
        window.waitForFinished(10000);
    }

    void screenshotShowsObject() {
        if (qEnvironmentVariableIsEmpty("DISPLAY")) QSKIP("needs a display (run under xvfb-run)");
        QTemporaryDir dir;
        const QString out = dir.filePath("shot.png");
        QByteArray err;
        QCOMPARE(run({"--scene", scene, "--screenshot", out, "--size", "800x600"},
                     QProcessEnvironment::systemEnvironment(), &err),
                 0);
        const QImage img(out);
        QCOMPARE(img.size(), QSize(800, 600));
        QSet<QRgb> colours;
        for (int y = 0; y < img.height(); y += 2)
            for (int x = 0; x < img.width(); x += 2) colours.insert(img.pixel(x, y));
        QVERIFY2(colours.size() > 50, "screenshot is blank or flat");
    }

    void classroomWindowBaseline() {
        // The whole window with its panels, classroom step-through shown,
        // from fresh settings so that no saved layout or recovery file leaks in.
        if (qEnvironmentVariableIsEmpty("DISPLAY")) QSKIP("needs a display (run under xvfb-run)");
        QTemporaryDir home;
        QProcessEnvironment env = trigrasp::test::childEnvironment(home.path());
        // A crashed session's recovery is waiting: an unattended screenshot
        // must not stop at the dialog that offers it (it waited for a click),
        // and leaves it for the next interactive start.
        const QString recovery = home.filePath("data/TriGrasp/TriGrasp/recovery");
        QVERIFY(QDir().mkpath(recovery));
        QVERIFY(QFile::copy(scene, recovery + "/recovery.trigrasp.json"));
        QFile info(recovery + "/recovery-info.json");
        QVERIFY(info.open(QIODevice::WriteOnly));
        info.write(R"({"format": "trigrasp.recovery/1", "source": "", "placed_contacts": 3,
                      "world_from_object": [1,0,0,0, 0,1,0,0, 0,0,1,0, 0,0,0,1]})");
        info.close();
        const QString out = home.filePath("window.png");
        QByteArray err;
        QCOMPARE(
            run({"--scene", scene, "--classroom", "--screenshot-window", out, "--size", "1280x800"},
                env, &err),
            0);
        QVERIFY(QFile::exists(recovery + "/recovery-info.json"));
        const QImage img(out);
        QVERIFY2(!img.isNull(), err.constData());
        const QString failure = trigrasp::test::checkBaseline(img, "window-classroom");
        QVERIFY2(failure.isEmpty(), qPrintable(failure));
    }
};

QTEST_GUILESS_MAIN(AppHeadlessTest)
#include "tst_app_headless.moc"
