// Two numbers that are compared in one message ("needs 2.241 N, its limit
// is 2.24 N") with enough decimals that they differ on screen when they
// differ at all: rounded alike they would contradict the message.
#pragma once

#include <QString>
#include <utility>

namespace trigrasp::widgets {

/// Both in the locale's fixed notation with at least DECIMALS decimals,
/// more (up to 9) until their texts differ.
std::pair<QString, QString> distinctNumbers(double a, double b, int decimals);

}  // namespace trigrasp::widgets
