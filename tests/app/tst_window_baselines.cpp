// The whole window and projector mode, in English and German, at the sizes
// a classroom meets (1024x768, 1280x720, 1600x900), as baselines: the
// trigrasp executable's --screenshot-window from fresh settings that hold
// only the language and the mode.
#include <QDir>
#include <QFile>
#include <QImage>
#include <QProcess>
#include <QTemporaryDir>
#include <QtTest>

#include "../support/ChildEnvironment.h"
#include "../support/ImageCompare.h"

class WindowBaselines : public QObject {
    Q_OBJECT

private slots:
    void windowAndProjector_data() {
        QTest::addColumn<QString>("language");
        QTest::addColumn<bool>("projector");
        QTest::addColumn<QSize>("size");
        for (const char* lang : {"en", "de"})
            for (bool projector : {false, true})
                for (const QSize size : {QSize(1024, 768), QSize(1280, 720), QSize(1600, 900)})
                    QTest::newRow(qPrintable(QString("%1-%2-%3x%4")
                                                 .arg(projector ? "projector" : "window", lang)
                                                 .arg(size.width())
                                                 .arg(size.height())))
                        << QString(lang) << projector << size;
    }
    void windowAndProjector() {
        if (qEnvironmentVariableIsEmpty("DISPLAY")) QSKIP("needs a display (run under xvfb-run)");
        QFETCH(QString, language);
        QFETCH(bool, projector);
        QFETCH(QSize, size);
        // Settings of this run only, inside the build directory.
        QTemporaryDir home(
            QStringLiteral(TRIGRASP_BINARY_DIR "/test-output/window-baselines-XXXXXX"));
        QVERIFY(home.isValid());
        QVERIFY(QDir().mkpath(home.filePath("config/TriGrasp")));
        QFile conf(home.filePath("config/TriGrasp/TriGrasp.conf"));
        QVERIFY(conf.open(QIODevice::WriteOnly));
        conf.write(QString("[prefs]\nlanguage=%1\nprojectorMode=%2\n")
                       .arg(language, projector ? "true" : "false")
                       .toUtf8());
        conf.close();
        QProcessEnvironment env = trigrasp::test::childEnvironment(home.path());
        const QString out = home.filePath("window.png");
        QProcess p;
        p.setProcessEnvironment(env);
        p.start(
            QStringLiteral(TRIGRASP_BINARY_DIR "/bin/trigrasp"),
            {"--scene", QStringLiteral(TRIGRASP_SOURCE_DIR "/assets/scenes/default.trigrasp.json"),
             "--screenshot-window", out, "--size",
             QString("%1x%2").arg(size.width()).arg(size.height())});
        QVERIFY(p.waitForFinished(120000));
        QCOMPARE(p.exitCode(), 0);
        const QImage img(out);
        QVERIFY2(!img.isNull(), p.readAllStandardError().constData());
        // The window is the size asked for: nothing in it (a dock's least
        // width in the large font) holds it wider or taller.
        QCOMPARE(img.size(), size);
        const QString failure =
            trigrasp::test::checkBaseline(img, QString(QTest::currentDataTag()));
        QVERIFY2(failure.isEmpty(), qPrintable(failure));
    }
};

QTEST_GUILESS_MAIN(WindowBaselines)
#include "tst_window_baselines.moc"
