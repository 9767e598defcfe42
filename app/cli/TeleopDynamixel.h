// trigrasp-cli teleop --backend dynamixel: the grasp driven onto a DYNAMIXEL
// servo hand (docs/dynamixel.md).
#pragma once

#include <QStringList>

#include "TeleopOptions.h"

namespace trigrasp::cli {

/// args: every teleop argument but --backend; returns the exit status.
int runDynamixelTeleop(const QStringList& args, const TeleopLoopFactory& makeLoop);

}  // namespace trigrasp::cli
