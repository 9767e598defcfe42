// The command-line modes of trigrasp that need no window.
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
    bool classroom = false;  ///< open with the classroom step-through shown
};

/// Exit status 2 with a message on stderr when the arguments are unusable.
bool parseOptions(const QStringList& args, Options& out, QString& error);

/// True when a display (X11 or Wayland) or a headless platform plugin with
/// a display is available; otherwise explains how to run under xvfb-run.
bool displayAvailable(QString& message);

}  // namespace trigrasp::app
