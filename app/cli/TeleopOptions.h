// trigrasp-cli teleop's options, for both backends (the TriGrasp protocol,
// and DYNAMIXEL with --hand): parsed by one parser, each backend giving its
// own ranges and required options; and what both do with them (the scene's
// grasp, stopping on a signal, the run's duration).
#pragma once

#include <QString>
#include <QStringList>
#include <csignal>
#include <functional>
#include <memory>

#include "hw/teleop/TeleopLoop.h"

namespace trigrasp::cli {

struct TeleopOptions {
    QString port, scene, log, hand;
    int baud = 115200, rateHz = 100;
    double durationS = 0.0;
    double approachTimeoutS = 5.0;
    double settleToleranceMm = 0.05;
    hw::TeleopMode mode = hw::TeleopMode::FollowHand;
};

/// What a backend accepts: the defaults in the TeleopOptions given to
/// parseTeleopOptions() and these.
struct TeleopRules {
    double minBaud = 50, maxBaud = 4e6, maxRateHz = 65535;
    bool takesHand = false;       ///< --hand accepted and required
    const char* portWanted = "";  ///< what --port should name, for the message when it is missing
};

/// Parses args (every teleop argument but --backend) into o; false with error set.
bool parseTeleopOptions(const QStringList& args, const TeleopRules& rules, TeleopOptions& o,
                        QString& error);

/// "trigrasp-cli teleop: MESSAGE" on stderr; returns the bad-input exit status.
int teleopBadInput(const QString& message);

/// The scene's grasp, checked (a scene that does not load, or whose initial
/// grasp is infeasible, is refused with the reason); in o's mode.
using TeleopLoopFactory = std::function<std::unique_ptr<hw::TeleopLoop>(const QString& scenePath)>;
std::unique_ptr<hw::TeleopLoop> loadTeleopLoop(const TeleopOptions& o,
                                               const TeleopLoopFactory& makeLoop, QString& error);

/// SIGINT, SIGTERM and SIGHUP noted instead of ending the process; the
/// signal's number once one came (0 before).
void catchTeleopStopSignals();
int teleopStopSignal();

}  // namespace trigrasp::cli
