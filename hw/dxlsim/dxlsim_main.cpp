// trigrasp-dxlsim: a simulated DYNAMIXEL X-series servo bus on a
// pseudo-terminal (or a serial device), for driving the DYNAMIXEL backend of
// trigrasp-cli teleop without a hand. See docs/dynamixel.md.
#include <poll.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <deque>
#include <random>
#include <vector>

#include "hw/dxlsim/DxlSimOptions.h"
#include "hw/dxlsim/ServoBus.h"
#include "hw/dynamixel/PacketDecoder.h"
#include "hw/sim/SimPort.h"
#include "hw/sim/SimProcess.h"

using namespace trigrasp::hw;
using namespace trigrasp::hw::dxlsim;
using trigrasp::hw::sim::processUs;
using trigrasp::hw::sim::stopRequested;

namespace {

/// Replies onto the line in order, each at its due time, with the faults asked for.
class LineSink : public ReplySink {
public:
    LineSink(const DxlSimOptions& o, sim::SimPort& port) : o_(o), port_(port), rng_(o.seed) {}

    void reply(const std::uint8_t* bytes, std::size_t n) override {
        if (muted) {
            ++mutedReplies;
            return;
        }
        Pending p;
        if (o_.junkP > 0 && chance() < o_.junkP) {
            const int k = std::uniform_int_distribution<int>(1, 8)(rng_);
            for (int i = 0; i < k; ++i) p.bytes.push_back(static_cast<std::uint8_t>(rng_() & 0xFF));
            ++junk;
        }
        p.bytes.insert(p.bytes.end(), bytes, bytes + n);
        if (o_.dropP > 0 && chance() < o_.dropP) {
            p.bytes.erase(
                p.bytes.end() - std::ptrdiff_t(n) +
                std::uniform_int_distribution<std::ptrdiff_t>(0, std::ptrdiff_t(n) - 1)(rng_));
            ++dropped;
        }
        if (o_.corruptP > 0 && chance() < o_.corruptP) {
            const std::size_t at =
                p.bytes.size() - n + std::uniform_int_distribution<std::size_t>(0, n - 1)(rng_);
            p.bytes[at] ^=
                static_cast<std::uint8_t>(1u << std::uniform_int_distribution<int>(0, 7)(rng_));
            ++corrupted;
        }
        std::uint64_t due = processUs();
        if (o_.slowMs > 0 && chance() < o_.slowP) {
            due += static_cast<std::uint64_t>(o_.slowMs * 1e3);
            ++slow;
        }
        if (!queue_.empty() && queue_.back().dueUs > due)
            due = queue_.back().dueUs;  // the bus keeps order
        p.dueUs = due;
        queue_.push_back(std::move(p));
        flush(processUs());
    }
    void flush(std::uint64_t now) {
        while (!queue_.empty() && queue_.front().dueUs <= now) {
            const auto& b = queue_.front().bytes;
            if (port_.fd() >= 0 &&
                ::write(port_.fd(), b.data(), b.size()) != static_cast<ssize_t>(b.size()))
                ++writeFailures;
            queue_.pop_front();
        }
    }
    bool muted = false;
    std::uint64_t junk = 0, dropped = 0, corrupted = 0, slow = 0, mutedReplies = 0,
                  writeFailures = 0;

private:
    struct Pending {
        std::uint64_t dueUs = 0;
        std::vector<std::uint8_t> bytes;
    };
    double chance() { return std::uniform_real_distribution<double>(0.0, 1.0)(rng_); }
    const DxlSimOptions& o_;
    sim::SimPort& port_;
    std::mt19937 rng_;
    std::deque<Pending> queue_;
};

void printStats(const ServoBus& bus, const dxl::PacketDecoder& dec, const LineSink& sink) {
    const BusStats& s = bus.stats();
    const dxl::DecoderStats& d = dec.stats();
    std::fprintf(
        stderr,
        "trigrasp-dxlsim: servos=%zu packets=%llu pings=%llu reads=%llu writes=%llu "
        "sync_reads=%llu "
        "sync_writes=%llu reboots=%llu statuses=%llu error_statuses=%llu bad_packets=%llu "
        "crc_errors=%llu "
        "junk_bytes_heard=%llu goals_before_setup=%llu goal_current_over_limit=%llu "
        "max_goal_current=%d "
        "writes_refused=%llu torque_on=%llu torque_off=%llu torque_on_without_watchdog=%llu "
        "watchdog_trips=%llu hardware_errors=%llu torque_on_at_exit=%d junk_sent=%llu dropped=%llu "
        "corrupted=%llu slow=%llu muted=%llu write_failures=%llu\n",
        bus.size(), (unsigned long long)s.packets, (unsigned long long)s.pings,
        (unsigned long long)s.reads, (unsigned long long)s.writes, (unsigned long long)s.syncReads,
        (unsigned long long)s.syncWrites, (unsigned long long)s.reboots,
        (unsigned long long)s.statuses, (unsigned long long)s.errorStatuses,
        (unsigned long long)d.badPackets(), (unsigned long long)d.badCrc,
        (unsigned long long)d.junkBytes, (unsigned long long)s.goalsBeforeSetup,
        (unsigned long long)s.goalCurrentOverLimit, int(s.maxGoalCurrent),
        (unsigned long long)s.writesRefused, (unsigned long long)s.torqueOn,
        (unsigned long long)s.torqueOff, (unsigned long long)s.torqueOnWithoutWatchdog,
        (unsigned long long)s.watchdogTrips, (unsigned long long)s.hardwareErrors,
        bus.torqueOnCount(), (unsigned long long)sink.junk, (unsigned long long)sink.dropped,
        (unsigned long long)sink.corrupted, (unsigned long long)sink.slow,
        (unsigned long long)sink.mutedReplies, (unsigned long long)sink.writeFailures);
}

}  // namespace

int main(int argc, char** argv) {
    for (int i = 1; i < argc; ++i)
        if (std::strcmp(argv[i], "--help") == 0 || std::strcmp(argv[i], "-h") == 0) {
            std::fputs(dxlSimUsage(), stdout);
            return 0;
        }
    std::string error;
    const auto opts = parseDxlSimOptions(argc, argv, error);
    if (!opts) {
        std::fprintf(stderr, "trigrasp-dxlsim: %s\n%s", error.c_str(), dxlSimUsage());
        return 2;
    }
    sim::installStopSignals();
    std::FILE* record = nullptr;
    if (!opts->record.empty()) {
        record = std::fopen(opts->record.c_str(), "w");
        if (!record) {
            std::fprintf(stderr, "trigrasp-dxlsim: --record %s: cannot create it: %s\n",
                         opts->record.c_str(), std::strerror(errno));
            return 2;
        }
        std::fputs("us,id,goal_current,goal_position,present_position,torque\n", record);
    }
    sim::SimPort port;
    if (!sim::openSimLine(port, opts->pty, opts->link, opts->port, opts->baud, "trigrasp-dxlsim"))
        return 1;
    ServoBus bus(opts->servos, opts->tauMs, opts->currentLimit);
    bus.setRecord(record);
    LineSink sink(*opts, port);
    dxl::PacketDecoder decoder;
    dxl::Packet packet;
    std::uint64_t firstPingUs = 0;
    bool silenced = false, faulted = false;
    std::uint8_t in[4096];
    while (!stopRequested()) {
        const std::uint64_t now = processUs();
        if (opts->quitAfterS > 0 && now > opts->quitAfterS * 1e6) break;
        if (firstPingUs == 0 && bus.anyPinged()) firstPingUs = now;
        const double sincePingS = firstPingUs ? double(now - firstPingUs) * 1e-6 : -1.0;
        if (!silenced && opts->silentId >= 0 && sincePingS >= opts->silentAtS) {
            silenced = true;
            bus.setSilent(std::uint8_t(opts->silentId), true);
            std::fprintf(stderr, "trigrasp-dxlsim: servo %d falls silent\n", opts->silentId);
        }
        if (!faulted && opts->hwErrorId >= 0 && sincePingS >= opts->hwErrorAtS) {
            faulted = true;
            bus.raiseHardwareError(std::uint8_t(opts->hwErrorId), opts->hwErrorBits);
            std::fprintf(stderr, "trigrasp-dxlsim: servo %d: hardware error 0x%02x\n",
                         opts->hwErrorId, opts->hwErrorBits);
        }
        const bool wasMuted = sink.muted;
        sink.muted = opts->muteAtS > 0 && sincePingS >= opts->muteAtS &&
                     (opts->muteMs <= 0 || sincePingS < opts->muteAtS + opts->muteMs * 1e-3);
        if (sink.muted != wasMuted)
            std::fprintf(stderr, "trigrasp-dxlsim: the bus %s\n",
                         sink.muted ? "stops answering" : "answers again");
        pollfd p{port.fd(), POLLIN, 0};
        ::poll(&p, 1, 1);
        const ssize_t got = (p.revents & POLLIN) ? ::read(port.fd(), in, sizeof in) : 0;
        const std::uint64_t at = processUs();
        bus.tick(at);
        std::size_t used = 0;
        while (got > 0 && used < std::size_t(got)) {
            used += decoder.feed(in + used, std::size_t(got) - used);
            while (decoder.next(packet)) bus.onPacket(packet, at, sink);
        }
        sink.flush(processUs());
    }
    printStats(bus, decoder, sink);
    if (record) std::fclose(record);
    return 0;
}
