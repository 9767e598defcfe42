// What both simulators' main loops share: the stop signals, the process
// clock, and opening the line and printing the path the host opens.
#pragma once

#include <cstdint>
#include <string>

namespace trigrasp::hw::sim {

class SimPort;

/// SIGINT and SIGTERM end the loop (stopRequested()); SIGPIPE is ignored.
void installStopSignals();
bool stopRequested();

/// Microseconds since the first call, on the monotonic clock.
std::uint64_t processUs();

/// Opens a pty (with its optional symlink) or a serial device, and prints
/// the path the host should open on stdout; on failure prints
/// "PROGRAM: reason" on stderr and returns false.
bool openSimLine(SimPort& port, bool pty, const std::string& link, const std::string& device,
                 int baud, const char* program);

}  // namespace trigrasp::hw::sim
