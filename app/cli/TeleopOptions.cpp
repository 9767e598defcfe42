#include "TeleopOptions.h"

#include <cstdio>

#include "Command.h"

namespace trigrasp::cli {
namespace {

volatile std::sig_atomic_t gStopSignal = 0;
void onStopSignal(int sig) { gStopSignal = sig; }

bool parseNumber(const QString& flag, const QString& text, double lo, double hi, double& out,
                 QString& error) {
    bool ok = false;
    out = text.toDouble(&ok);
    if (ok && out >= lo && out <= hi) return true;
    error = QString("%1: expected a number in [%2, %3], got '%4'")
                .arg(flag, QString::number(lo, 'g', 10), QString::number(hi, 'g', 10), text);
    return false;
}

}  // namespace

bool parseTeleopOptions(const QStringList& args, const TeleopRules& rules, TeleopOptions& o,
                        QString& error) {
    for (qsizetype i = 0; i < args.size(); ++i) {
        const QString& a = args[i];
        if (i + 1 >= args.size()) {
            error = QString("%1: expected a value after it, got the end of the arguments").arg(a);
            return false;
        }
        const QString v = args[++i];
        double x = 0;
        if (a == "--port")
            o.port = v;
        else if (a == "--scene")
            o.scene = v;
        else if (a == "--log")
            o.log = v;
        else if (a == "--hand" && rules.takesHand)
            o.hand = v;
        else if (a == "--baud") {
            if (!parseNumber(a, v, rules.minBaud, rules.maxBaud, x, error)) return false;
            o.baud = int(x);
        } else if (a == "--rate") {
            if (!parseNumber(a, v, 1, rules.maxRateHz, x, error)) return false;
            o.rateHz = int(x);
        }
        // At most 2e6 s (23 days): the run's timer counts int milliseconds.
        else if (a == "--duration") {
            if (!parseNumber(a, v, 0, 2e6, o.durationS, error)) return false;
        } else if (a == "--approach-timeout") {
            if (!parseNumber(a, v, 0.1, 3600, o.approachTimeoutS, error)) return false;
        }
        // At most the approach tolerance (2 mm): a finger moving more is not at rest near its
        // target.
        else if (a == "--settle-tolerance") {
            if (!parseNumber(a, v, 0.001, 2, o.settleToleranceMm, error)) return false;
        } else if (a == "--mode") {
            if (v != "follow" && v != "drive") {
                error = QString("--mode: expected follow or drive, got '%1'").arg(v);
                return false;
            }
            o.mode = v == "follow" ? hw::TeleopMode::FollowHand : hw::TeleopMode::Drive;
        } else {
            error = QString("unexpected argument '%1 %2'; see --help").arg(a, v);
            return false;
        }
    }
    if (o.port.isEmpty())
        error = QString("--port: missing; expected %1").arg(QLatin1String(rules.portWanted));
    else if (rules.takesHand && o.hand.isEmpty())
        error = "--hand: missing; expected a *.hand.json file with \"servos\"";
    else if (o.scene.isEmpty())
        error = "--scene: missing; expected a *.trigrasp.json file";
    return error.isEmpty();
}

int teleopBadInput(const QString& message) {
    std::fprintf(stderr, "trigrasp-cli teleop: %s\n", qPrintable(message));
    return kBadInput;
}

std::unique_ptr<hw::TeleopLoop> loadTeleopLoop(const TeleopOptions& o,
                                               const TeleopLoopFactory& makeLoop, QString& error) {
    std::unique_ptr<hw::TeleopLoop> loop;
    try {
        loop = makeLoop(o.scene);
    } catch (const std::exception& e) {
        error = QString("--scene %1: %2").arg(o.scene, e.what());
        return nullptr;
    }
    if (!loop->tracker().initial().feasible) {
        error =
            QString("--scene %1: the initial grasp is not feasible: %2")
                .arg(o.scene, QString::fromStdString(loop->tracker().initial().reason.english()));
        return nullptr;
    }
    loop->setMode(o.mode);
    return loop;
}

void catchTeleopStopSignals() {
    for (int sig : {SIGINT, SIGTERM, SIGHUP}) std::signal(sig, onStopSignal);
}

int teleopStopSignal() { return gStopSignal; }

}  // namespace trigrasp::cli
