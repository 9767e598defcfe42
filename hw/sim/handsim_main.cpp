// trigrasp-handsim: a simulated hand on a pseudo-terminal or serial device,
// for developing and testing the host without hardware.
#include <poll.h>
#include <pthread.h>
#include <sched.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <random>
#include <thread>

#include "hw/codec/FrameDecoder.h"
#include "hw/sim/HandModel.h"
#include "hw/sim/SimOptions.h"
#include "hw/sim/SimPort.h"
#include "hw/sim/SimProcess.h"

using namespace trigrasp::hw;
using namespace trigrasp::hw::sim;

namespace {

/// Encodes frames onto the line, dropping or corrupting some when asked.
class LineSink : public FrameSink {
public:
    LineSink(const SimOptions& o, SimPort& port) : o_(o), port_(port), rng_(o.seed) {}
    void send(const Message& m, std::uint16_t seq) override {
        std::uint8_t buf[kMaxWireFrame];
        const std::size_t n = encodeFrame(m, seq, buf);
        if (port_.fd() < 0 || silent) return;
        if (o_.dropP > 0 && chance_(rng_) < o_.dropP) {
            ++dropped;
            return;
        }
        if (o_.corruptP > 0 && chance_(rng_) < o_.corruptP) {
            const std::size_t at = std::uniform_int_distribution<std::size_t>(0, n - 2)(rng_);
            buf[at] ^=
                static_cast<std::uint8_t>(1u << std::uniform_int_distribution<int>(0, 7)(rng_));
            ++corrupted;
        }
        const ssize_t w = ::write(port_.fd(), buf, n);
        if (w != static_cast<ssize_t>(n)) ++writeFailures;
    }
    bool silent = false;
    std::uint64_t dropped = 0, corrupted = 0, writeFailures = 0;

private:
    const SimOptions& o_;
    SimPort& port_;
    std::mt19937 rng_;
    std::uniform_real_distribution<double> chance_{0.0, 1.0};
};

bool openLine(const SimOptions& o, SimPort& port) {
    return openSimLine(port, o.pty, o.link, o.port, o.baud, "trigrasp-handsim");
}

void printStats(const HandModel& hand, const FrameDecoder& dec, const LineSink& sink) {
    const HandStats& s = hand.stats();
    std::fprintf(
        stderr,
        "trigrasp-handsim: hellos=%llu commands=%llu forces=%llu lost=%llu refused=%llu "
        "watchdog=%llu "
        "estops=%llu telemetry=%llu bad_frames=%llu crc_errors=%llu dropped=%llu corrupted=%llu "
        "late=%llu median_gap_ms=%llu p90_gap_ms=%llu p99_gap_ms=%llu max_gap_ms=%llu "
        "write_failures=%llu\n",
        (unsigned long long)s.hellos, (unsigned long long)s.commands,
        (unsigned long long)s.forceCommands, (unsigned long long)s.lost,
        (unsigned long long)s.refused, (unsigned long long)s.watchdogTrips,
        (unsigned long long)s.estops, (unsigned long long)s.telemetrySent,
        (unsigned long long)dec.stats().badFrames(), (unsigned long long)dec.stats().badCrc,
        (unsigned long long)sink.dropped, (unsigned long long)sink.corrupted,
        (unsigned long long)s.gaps.late(), (unsigned long long)s.gaps.quantileMs(0.5),
        (unsigned long long)s.gaps.quantileMs(0.9), (unsigned long long)s.gaps.quantileMs(0.99),
        (unsigned long long)(s.gaps.maxUs() / 1000), (unsigned long long)sink.writeFailures);
}

}  // namespace

int main(int argc, char** argv) {
    for (int i = 1; i < argc; ++i)
        if (std::strcmp(argv[i], "--help") == 0 || std::strcmp(argv[i], "-h") == 0) {
            std::fputs(simUsage(), stdout);
            return 0;
        }
    std::string error;
    const auto opts = parseSimOptions(argc, argv, error);
    if (!opts) {
        std::fprintf(stderr, "trigrasp-handsim: %s\n%s", error.c_str(), simUsage());
        return 2;
    }
    installStopSignals();
    // A hand's firmware keeps its own time: at real-time priority where the
    // system allows it, the gaps it counts are the host's, not its own
    // scheduling delays on a busy machine.
    sched_param rt{};
    rt.sched_priority = 10;
    if (const int e = ::pthread_setschedparam(::pthread_self(), SCHED_FIFO, &rt); e != 0)
        std::fprintf(
            stderr,
            "trigrasp-handsim: normal priority (SCHED_FIFO: %s): the gaps it counts include its "
            "own scheduling delays\n",
            std::strerror(e));
    SimPort port;
    if (!openLine(*opts, port)) return 1;
    LineSink sink(*opts, port);
    HandModel hand(opts->hand, sink);
    FrameDecoder decoder;
    std::uint64_t firstHelloUs = 0;
    bool stalled = false, muted = false, stoppedReading = false, disconnected = false,
         wasStalling = false;
    std::uint8_t in[4096];
    while (!stopRequested()) {
        const std::uint64_t now = processUs();
        if (opts->quitAfterS > 0 && now > opts->quitAfterS * 1e6) break;
        if (firstHelloUs == 0 && hand.stats().hellos > 0) firstHelloUs = now;
        const double sinceHelloS = firstHelloUs ? double(now - firstHelloUs) * 1e-6 : -1.0;
        const bool stalling = opts->stallMs > 0 && sinceHelloS >= opts->stallAtS &&
                              sinceHelloS < opts->stallAtS + opts->stallMs * 1e-3;
        if (stalling && !stalled)
            std::fprintf(stderr, "trigrasp-handsim: stalling %.0f ms\n", opts->stallMs);
        stalled = stalled || stalling;
        const bool muting = opts->muteMs > 0 && sinceHelloS >= opts->muteAtS &&
                            sinceHelloS < opts->muteAtS + opts->muteMs * 1e-3;
        if (muting && !muted)
            std::fprintf(stderr, "trigrasp-handsim: muted for %.0f ms\n", opts->muteMs);
        muted = muted || muting;
        const bool notReading = opts->noReadMs > 0 && sinceHelloS >= opts->noReadAtS &&
                                sinceHelloS < opts->noReadAtS + opts->noReadMs * 1e-3;
        if (notReading && !stoppedReading)
            std::fprintf(stderr, "trigrasp-handsim: not reading for %.0f ms\n", opts->noReadMs);
        stoppedReading = stoppedReading || notReading;
        hand.setTipSensorFault(opts->nanTipAtS > 0 && sinceHelloS >= opts->nanTipAtS);
        if (!disconnected && opts->disconnectAfterS > 0 && sinceHelloS >= opts->disconnectAfterS) {
            disconnected = true;
            std::fprintf(stderr, "trigrasp-handsim: disconnecting for %.0f ms\n", opts->reappearMs);
            port.close();
            std::this_thread::sleep_for(
                std::chrono::microseconds(std::int64_t(opts->reappearMs * 1e3)));
            if (!openLine(*opts, port)) return 1;
            continue;
        }
        pollfd p{port.fd(), POLLIN, 0};
        ssize_t got = 0;
        if (stalling || notReading) {
            // Not reading: what the host sends queues up in the line, as in a UART's buffer.
            std::this_thread::sleep_for(std::chrono::milliseconds(1));
            if (notReading) hand.holdWatchdog(processUs());
        } else {
            ::poll(&p, 1, 1);
            got = ::read(port.fd(), in, sizeof in);
        }
        const std::uint64_t at = processUs();
        // Coming out of a stall the hand's own clock runs first: its
        // watchdog sees the silence before it reads what queued up
        // meanwhile (the host's HELLOs would otherwise re-arm it unseen).
        sink.silent = stalling || muting;
        if (wasStalling && !stalling) hand.tick(at);
        wasStalling = stalling;
        if (got > 0) {
            const std::uint8_t* q = in;
            std::size_t left = static_cast<std::size_t>(got);
            while (left > 0) {
                const std::size_t used = decoder.feed(q, left);
                q += used;
                left -= used;
                if (decoder.hasFrame()) hand.onFrame(decoder.frame(), at);
            }
        }
        if (!stalling) hand.tick(at);
    }
    printStats(hand, decoder, sink);
    return 0;
}
