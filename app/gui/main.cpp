// trigrasp: the desktop application, and its headless screenshot and
// frame-benchmark modes.
#include <QApplication>
#include <QDir>
#include <QOpenGLContext>
#include <QSurfaceFormat>
#include <QTemporaryDir>
#include <QThread>
#include <QTimer>
#include <cmath>
#include <cstdio>

#include "FileController.h"
#include "FrameBench.h"
#include "Headless.h"
#include "Language.h"
#include "MainWindow.h"
#include "QualityMapBench.h"
#include "document/GraspDocument.h"
#include "hand/HandPanel.h"
#include "hw/link/LinkReport.h"
#include "panels/ClassroomPanel.h"
#include "panels/SolutionExport.h"
#include "viewport/OffscreenView.h"
#include "viewport/Viewport.h"

namespace {

constexpr const char* kUsage =
    "Usage: trigrasp [--scene FILE.trigrasp.json] [--mesh FILE]\n"
    "                [--screenshot OUT.png] [--screenshot-window OUT.png] [--size WxH]\n"
    "                [--bench-frames N] [--bench-quality-map N [--map-measure NAME]]\n"
    "                [--classroom]\n"
    "                [--connect PORT [--baud B] [--stream] [--duration S]]\n"
    "--connect opens the window connected to the hand on PORT (holding: heartbeats only);\n"
    "--stream then approaches and streams forces; --duration closes the window after S seconds\n"
    "and prints the link statistics as one JSON line on stdout (exit 1 when no TELEMETRY came).\n";

QStringList argumentList(int argc, char** argv) {
    QStringList out;
    for (int i = 0; i < argc; ++i) out << QString::fromLocal8Bit(argv[i]);
    return out;
}

int noOpenGl(const QString& reason) {
    std::fprintf(
        stderr,
        "trigrasp: %s\nOpenGL 3.3 is needed. On a machine without a display run it "
        "under a virtual X server:\n  xvfb-run -a -s \"-screen 0 1280x1024x24\" trigrasp ...\n",
        qPrintable(reason));
    return 2;
}

int screenshot(trigrasp::widgets::GraspDocument& doc, const trigrasp::app::Options& o) {
    trigrasp::widgets::OffscreenView view;
    QString error;
    if (!view.create(o.size, &error)) return noOpenGl(error);
    doc.setViewSize(o.size);
    trigrasp::widgets::Camera camera;  // the scene's saved view, as the window shows it
    camera.show(doc.scene().camera, doc.viewState().objectCentre,
                doc.viewState().objectRadius * 1.3f);
    const QImage image = view.render(doc.viewState(), camera);
    if (!trigrasp::widgets::writeImageFile(image, o.screenshotPath, &error)) {
        std::fprintf(stderr, "trigrasp: %s\n", qPrintable(error));
        return 1;
    }
    return 0;
}

int grabWindow(trigrasp::app::MainWindow& window, const trigrasp::app::Options& o) {
    window.resize(o.size);
    // Let the window lay out, the GL view initialise and paint once.
    for (int i = 0; i < 5; ++i) {
        QCoreApplication::processEvents();
        QThread::msleep(20);
    }
    window.viewport()->showSceneView(window.document()->scene().camera);
    QCoreApplication::processEvents();
    const QImage image = window.grab().toImage();
    QString error;
    if (!trigrasp::widgets::writeImageFile(image, o.windowScreenshotPath, &error)) {
        std::fprintf(stderr, "trigrasp: %s\n", qPrintable(error));
        return 1;
    }
    return 0;
}

/// --connect: the Hand dock in front, connected (and streaming); with
/// --duration the statistics as JSON once the time is up.
int runConnected(trigrasp::app::MainWindow& window, const trigrasp::app::Options& o) {
    trigrasp::widgets::HandPanel* hand = window.handPanel();
    window.showHandDock();
    hand->connectTo(o.connectPort, o.baud, o.stream);
    if (o.durationS <= 0) return QApplication::exec();
    int status = 0;
    QTimer::singleShot(static_cast<int>(std::lround(o.durationS * 1000.0)), &window, [&] {
        const trigrasp::hw::HandSnapshot& s = hand->snapshot();
        std::printf("%s\n", trigrasp::hw::linkStatsJson(s).constData());
        std::fflush(stdout);
        status = s.counters.telemetryReceived > 0 ? 0 : 1;
        QApplication::exit(
            status);  // the link closes with the window (ESTOP first when commanding)
    });
    QApplication::exec();
    return status;
}

}  // namespace

int main(int argc, char** argv) {
    using namespace trigrasp;
    const QStringList args = argumentList(argc, argv);
    if (args.contains("--help") || args.contains("-h")) {
        std::fputs(kUsage, stdout);
        return 0;
    }
    app::Options options;
    QString error;
    if (!app::parseOptions(args, options, error)) {
        std::fprintf(stderr, "trigrasp: %s\n%s", qPrintable(error), kUsage);
        return 2;
    }
    if (!app::displayAvailable(error)) {
        std::fprintf(stderr, "trigrasp: %s\n", qPrintable(error));
        return 2;
    }
    QSurfaceFormat::setDefaultFormat(widgets::defaultSurfaceFormat());
    QApplication application(argc, argv);
    QApplication::setApplicationName("TriGrasp");
    QApplication::setOrganizationName("TriGrasp");
    // The saved (or the system's) language, before any window or text exists.
    app::Language::instance().restore();

    widgets::GraspDocument document;
    if (options.scenePath.isEmpty() && options.meshPath.isEmpty())
        options.scenePath = QDir(QCoreApplication::applicationDirPath())
                                .filePath("../../assets/scenes/default.trigrasp.json");
    // Opened as File > Open opens, with the same warnings (no undo yet, no dialog).
    const QString path = options.scenePath.isEmpty() ? options.meshPath : options.scenePath;
    app::FileController opener(&document, nullptr, nullptr);
    const bool loaded = opener.open(path, &error, app::FileController::Remember::No);
    if (!loaded) {
        std::fprintf(stderr, "trigrasp: %s\n", qPrintable(error));
        // The headless modes have nothing to show; the window opens and says why.
        if (!options.screenshotPath.isEmpty() || options.benchFrames > 0 ||
            options.benchQualityMap > 0)
            return 2;
    }
    const QStringList warnings = opener.lastOpenWarnings();
    for (const QString& w : warnings)
        std::fprintf(stderr, "trigrasp: warning: %s\n", qPrintable(w));
    if (!options.screenshotPath.isEmpty()) return screenshot(document, options);
    if (options.benchFrames > 0) return app::runFrameBench(document, options);
    if (options.benchQualityMap > 0) return app::runQualityMapBench(document, options);

    QOpenGLContext probe;
    if (!probe.create()) return noOpenGl(QStringLiteral("no OpenGL context could be created"));
    // The headless modes above render without a window and work on any platform.
    if (!app::MainWindow::platformCanShowWindow())
        return noOpenGl(
            QStringLiteral(
                "the window needs a display platform (xcb or wayland), got QT_QPA_PLATFORM=%1; "
                "--screenshot and --bench-frames work on it")
                .arg(QGuiApplication::platformName()));

    // A window screenshot runs unattended: a recovery folder of its own, so
    // that a crashed session's recovery is not offered in a dialog that would
    // wait for a click (and is left for the next interactive start).
    QTemporaryDir ownRecovery;
    const bool unattended = !options.windowScreenshotPath.isEmpty() || options.durationS > 0;
    app::MainWindow window(&document, nullptr, unattended ? ownRecovery.path() : QString());
    window.show();
    if (!loaded)
        window.showOpenFailure(path, error);
    else if (options.windowScreenshotPath
                 .isEmpty())  // the user's window: the warnings printed above, where they are seen
        window.showOpenNotes(path, opener.lastUnitGuess(), warnings);
    if (options.classroom) {
        window.setClassroomMode(true);
        window.classroom()->setCurrentStep(2);
    }
    if (!options.windowScreenshotPath.isEmpty()) return grabWindow(window, options);
    if (!options.connectPort.isEmpty()) return runConnected(window, options);
    return QApplication::exec();
}
