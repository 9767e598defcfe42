#include "hw/sim/SimProcess.h"

#include <chrono>
#include <csignal>
#include <cstdio>

#include "hw/sim/SimPort.h"

namespace trigrasp::hw::sim {

namespace {
volatile std::sig_atomic_t gStop = 0;
void onSignal(int) { gStop = 1; }
}  // namespace

void installStopSignals() {
    std::signal(SIGINT, onSignal);
    std::signal(SIGTERM, onSignal);
    std::signal(SIGPIPE, SIG_IGN);
}

bool stopRequested() { return gStop != 0; }

std::uint64_t processUs() {
    static const auto start = std::chrono::steady_clock::now();
    return static_cast<std::uint64_t>(std::chrono::duration_cast<std::chrono::microseconds>(
                                          std::chrono::steady_clock::now() - start)
                                          .count());
}

bool openSimLine(SimPort& port, bool pty, const std::string& link, const std::string& device,
                 int baud, const char* program) {
    const bool ok = pty ? port.openPty(link) : port.openDevice(device, baud);
    if (!ok) {
        std::fprintf(stderr, "%s: %s\n", program, port.error().c_str());
        return false;
    }
    std::printf("%s\n", link.empty() ? port.path().c_str() : link.c_str());
    std::fflush(stdout);
    return true;
}

}  // namespace trigrasp::hw::sim
