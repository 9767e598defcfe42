#include "Headless.h"

#include <QCoreApplication>
#include <QHash>
#include <QRegularExpression>
#include <QStringList>

namespace trigrasp::app {

bool parseOptions(const QStringList& args, Options& out, QString& error) {
    QHash<QString, QString> given;  // each option's value, to refuse a second one
    for (int i = 1; i < args.size(); ++i) {
        const QString a = args[i];
        if (a.startsWith(QLatin1String("--")) && given.contains(a)) {
            // The last one silently won; say it instead.
            error = a == "--classroom" || a == "--stream"
                        ? QStringLiteral("%1 given twice: expected it once").arg(a)
                        : QStringLiteral("%1 given twice: expected one, got '%2' and '%3'")
                              .arg(a, given.value(a), args.value(i + 1));
            return false;
        }
        if (a.startsWith(QLatin1String("--"))) given.insert(a, args.value(i + 1));
        auto value = [&](QString& into) {
            if (i + 1 >= args.size()) {
                error = QStringLiteral("%1 needs a value").arg(a);
                return false;
            }
            into = args[++i];
            return true;
        };
        if (a == "--scene") {
            if (!value(out.scenePath)) return false;
        } else if (a == "--mesh") {
            if (!value(out.meshPath)) return false;
        } else if (a == "--screenshot") {
            if (!value(out.screenshotPath)) return false;
        } else if (a == "--screenshot-window") {
            if (!value(out.windowScreenshotPath)) return false;
        } else if (a == "--classroom")
            out.classroom = true;
        else if (a == "--stream")
            out.stream = true;
        else if (a == "--connect") {
            if (!value(out.connectPort)) return false;
            if (out.connectPort.trimmed().isEmpty()) {
                error = QStringLiteral(
                    "--connect expects the hand's serial port (a device or a path), got ''");
                return false;
            }
        } else if (a == "--baud") {
            QString s;
            if (!value(s)) return false;
            bool ok = false;
            out.baud = s.toInt(&ok);
            if (!ok || out.baud < 50 || out.baud > 4'000'000) {
                error = QStringLiteral("--baud expects an integer between 50 and 4000000, got '%1'")
                            .arg(s);
                return false;
            }
        } else if (a == "--duration") {
            QString s;
            if (!value(s)) return false;
            bool ok = false;
            out.durationS = s.toDouble(&ok);
            // At most 2e6 s (23 days): the timer counts int milliseconds.
            if (!ok || !(out.durationS > 0) || out.durationS > 2e6) {
                error = QStringLiteral(
                            "--duration expects a number of seconds in (0, 2000000], got '%1'")
                            .arg(s);
                return false;
            }
        } else if (a == "--size") {
            QString s;
            if (!value(s)) return false;
            const auto m = QRegularExpression("^(\\d+)x(\\d+)$").match(s);
            if (!m.hasMatch() || m.captured(1).toInt() < 16 || m.captured(2).toInt() < 16 ||
                m.captured(1).toInt() > 8192 || m.captured(2).toInt() > 8192) {
                error = QStringLiteral("--size expects WIDTHxHEIGHT between 16 and 8192, got '%1'")
                            .arg(s);
                return false;
            }
            out.size = QSize(m.captured(1).toInt(), m.captured(2).toInt());
        } else if (a == "--bench-frames") {
            QString s;
            if (!value(s)) return false;
            bool ok = false;
            out.benchFrames = s.toInt(&ok);
            if (!ok || out.benchFrames <= 0) {
                error =
                    QStringLiteral("--bench-frames expects a positive integer, got '%1'").arg(s);
                return false;
            }
        } else if (a == "--bench-quality-map") {
            QString s;
            if (!value(s)) return false;
            bool ok = false;
            out.benchQualityMap = s.toInt(&ok);
            if (!ok || out.benchQualityMap <= 0) {
                error = QStringLiteral("--bench-quality-map expects a positive integer, got '%1'")
                            .arg(s);
                return false;
            }
        } else if (a == "--map-measure") {
            if (!value(out.mapMeasure)) return false;
        } else if (!a.startsWith('-') && out.scenePath.isEmpty() && out.meshPath.isEmpty()) {
            // A file given without a flag: a scene or a mesh by its name.
            (a.endsWith(".trigrasp.json") ? out.scenePath : out.meshPath) = a;
        } else {
            error = QStringLiteral("unknown argument '%1' (see --help)").arg(a);
            return false;
        }
    }
    // Options that exclude each other: one document, one headless job.
    if (!out.scenePath.isEmpty() && !out.meshPath.isEmpty()) {
        error = QStringLiteral("expected --scene or --mesh, got both ('%1' and '%2')")
                    .arg(out.scenePath, out.meshPath);
        return false;
    }
    const int jobs = !out.screenshotPath.isEmpty() + !out.windowScreenshotPath.isEmpty() +
                     (out.benchFrames > 0) + (out.benchQualityMap > 0);
    if (jobs > 1) {
        error = QStringLiteral(
                    "expected one of --screenshot, --screenshot-window, --bench-frames and "
                    "--bench-quality-map, got %1 of them")
                    .arg(jobs);
        return false;
    }
    if (!out.mapMeasure.isEmpty() && out.benchQualityMap == 0) {
        error = QStringLiteral("--map-measure goes with --bench-quality-map N");
        return false;
    }
    if (out.connectPort.isEmpty()) {
        for (const char* flag : {"--baud", "--stream", "--duration"})
            if (given.contains(QLatin1String(flag))) {
                error = QStringLiteral("%1 needs --connect PORT: it is an option of the hand link")
                            .arg(flag);
                return false;
            }
    } else if (jobs > 0) {
        error = QStringLiteral(
            "--connect opens the window connected; it cannot go with --screenshot, "
            "--screenshot-window or --bench-frames");
        return false;
    }
    return true;
}

bool displayAvailable(QString& message) {
    const QByteArray platform = qgetenv("QT_QPA_PLATFORM");
    const bool hasDisplay = !qgetenv("DISPLAY").isEmpty() || !qgetenv("WAYLAND_DISPLAY").isEmpty();
    if (hasDisplay) return true;
    message =
        QStringLiteral(
            "trigrasp needs a display with OpenGL 3.3 and none is available (DISPLAY is not "
            "set%1).\n"
            "Run it under a virtual X server, for example:\n"
            "  xvfb-run -a -s \"-screen 0 1280x1024x24\" trigrasp ...")
            .arg(platform.isEmpty()
                     ? QString()
                     : QStringLiteral(", QT_QPA_PLATFORM=%1").arg(QString::fromLatin1(platform)));
    return false;
}

}  // namespace trigrasp::app
