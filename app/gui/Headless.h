// The command line of trigrasp, and its modes that need no window.
#pragma once

#include <QSize>
#include <QString>

namespace trigrasp::app {

struct Options {
    QString scenePath;
    QString meshPath;
    QString screenshotPath;
    QString windowScreenshotPath;
    QSize size{1280, 720};
    int benchFrames = 0;
    int benchQualityMap = 0;  ///< --bench-quality-map N: map refreshes to time
    QString mapMeasure;       ///< --map-measure NAME, with --bench-quality-map
    bool classroom = false;   ///< open with the classroom step-through shown
    QString connectPort;     ///< --connect: the hand's serial port, connected when the window opens
    int baud = 115200;       ///< --baud, with --connect
    bool stream = false;     ///< --stream: approach and stream once the hand answers
    double durationS = 0.0;  ///< --duration: close after this long, the link statistics on stdout
};

/// Exit status 2 with a message on stderr when the arguments are unusable.
bool parseOptions(const QStringList& args, Options& out, QString& error);

/// True when a display (X11 or Wayland) or a headless platform plugin with
/// a display is available; otherwise explains how to run under xvfb-run.
bool displayAvailable(QString& message);

}  // namespace trigrasp::app
