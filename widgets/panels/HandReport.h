// The scene's hand in the window's report (File > Export > Report): its
// joints with their values, limits and torques tau = J^T ff, and each
// finger's reach, in the C locale like every file the window writes.
#pragma once

#include <QJsonObject>

namespace trigrasp::widgets {

class HandTrack;

/// {"robot", "torque_convention", "joints": [{name, finger (1-3 or null),
/// type, q, lower, upper, torque, effort_limit, load, over_limit}],
/// "fingers": [{tip_link, reached, distance, tip_centre, target}]}; limits
/// that are infinite and a missing effort limit are null.
QJsonObject handToJson(const HandTrack& hand);

}  // namespace trigrasp::widgets
