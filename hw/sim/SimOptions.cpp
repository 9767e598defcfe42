#include "hw/sim/SimOptions.h"

#include <cstdlib>

namespace trigrasp::hw::sim {
namespace {

bool number(const std::string& s, double lo, double hi, double& out) {
    char* end = nullptr;
    out = std::strtod(s.c_str(), &end);
    return !s.empty() && end && *end == '\0' && out >= lo && out <= hi;
}

}  // namespace

const char* simUsage() {
    return "Usage: trigrasp-handsim [--pty [--link PATH] | --port PATH [--baud B]]\n"
           "       [--max-force N] [--motion none|lift|sway|turn] [--motion-period S]\n"
           "       [--protocol-version V] [--fingers N] [--tip-offset-mm MM] [--tip-jitter-mm MM]\n"
           "       [--telemetry-hz HZ] [--drop P] [--corrupt P] [--stall-ms MS [--stall-at S]]\n"
           "       [--mute-ms MS [--mute-at S]] [--disconnect-after S [--reappear-ms MS]]\n"
           "       [--noread-ms MS [--noread-at S]] [--nan-tip-at S] [--quit-after S] [--seed N]\n"
           "Simulates a three-fingered hand speaking the TriGrasp hand link protocol.\n"
           "With --pty (the default) it prints the pseudo-terminal's path on stdout.\n"
           "--stall-ms: neither reads nor sends (what the host sends queues up);\n"
           "--mute-ms: sends nothing but still obeys the host (hand-to-host traffic lost).\n"
           "--noread-ms: reads nothing (the host's output backs up), keeps sending TELEMETRY and\n"
           "holding its command, its watchdog paused.\n"
           "--tip-offset-mm: finger 1 is blocked by the object MM short of the first target it is "
           "sent,\n"
           "along x (from +x when positive): it never passes that plane, whatever it is sent "
           "later.\n"
           "--tip-jitter-mm: TELEMETRY reports finger 1's x alternately MM/2 above and below "
           "(noise).\n"
           "--nan-tip-at: from then on TELEMETRY reports finger 1's x as NaN (a failed sensor).\n"
           "Times of --stall-at, --mute-at, --noread-at, --nan-tip-at and --disconnect-after "
           "count\n"
           "from the first HELLO.\n";
}

std::optional<SimOptions> parseSimOptions(int argc, char** argv, std::string& error) {
    SimOptions o;
    struct Num {
        const char* flag;
        double lo, hi;
        double* out;
    };
    double maxForce = o.hand.maxForceN, hz = o.hand.telemetryHz, baud = o.baud, seed = o.seed;
    double period = o.hand.motion.periodS;
    double version = o.hand.protocolVersion, fingers = o.hand.fingers, tipOffsetMm = 0.0,
           tipJitterMm = 0.0;
    const Num nums[] = {
        {"--max-force", 0.0, 1e6, &maxForce},
        {"--telemetry-hz", 1.0, 5000.0, &hz},
        {"--baud", 50.0, 4e6, &baud},
        {"--drop", 0.0, 1.0, &o.dropP},
        {"--corrupt", 0.0, 1.0, &o.corruptP},
        {"--stall-ms", 0.0, 60000.0, &o.stallMs},
        {"--stall-at", 0.0, 3600.0, &o.stallAtS},
        {"--mute-ms", 0.0, 60000.0, &o.muteMs},
        {"--mute-at", 0.0, 3600.0, &o.muteAtS},
        {"--disconnect-after", 0.0, 3600.0, &o.disconnectAfterS},
        {"--reappear-ms", 0.0, 60000.0, &o.reappearMs},
        {"--quit-after", 0.0, 1e6, &o.quitAfterS},
        {"--seed", 0.0, 4e9, &seed},
        {"--motion-period", 0.1, 3600.0, &period},
        {"--protocol-version", 0.0, 255.0, &version},
        {"--fingers", 0.0, 255.0, &fingers},
        {"--tip-offset-mm", -100.0, 100.0, &tipOffsetMm},
        {"--nan-tip-at", 0.0, 3600.0, &o.nanTipAtS},
        {"--tip-jitter-mm", 0.0, 100.0, &tipJitterMm},
        {"--noread-ms", 0.0, 60000.0, &o.noReadMs},
        {"--noread-at", 0.0, 3600.0, &o.noReadAtS},
    };
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        const bool hasValue = i + 1 < argc;
        if (a == "--pty") {
            o.pty = true;
            continue;
        }
        if ((a == "--port" || a == "--link" || a == "--motion" || a == "--name") && !hasValue) {
            error = a + " expects a value, got the end of the arguments";
            return std::nullopt;
        }
        if (a == "--port") {
            o.pty = false;
            o.port = argv[++i];
            continue;
        }
        if (a == "--link") {
            o.link = argv[++i];
            continue;
        }
        if (a == "--name") {
            o.hand.name = argv[++i];
            continue;
        }
        if (a == "--motion") {
            const auto kind = RigidMotion::parse(argv[++i]);
            if (!kind) {
                error =
                    std::string("--motion expects none, lift, sway or turn, got '") + argv[i] + "'";
                return std::nullopt;
            }
            o.hand.motion.kind = *kind;
            continue;
        }
        bool matched = false;
        for (const Num& n : nums) {
            if (a != n.flag) continue;
            matched = true;
            if (!hasValue || !number(argv[i + 1], n.lo, n.hi, *n.out)) {
                error = a + " expects a number in [" + std::to_string(n.lo) + ", " +
                        std::to_string(n.hi) + "], got '" + (hasValue ? argv[i + 1] : "") + "'";
                return std::nullopt;
            }
            ++i;
        }
        if (!matched) {
            error = "unknown option '" + a + "'";
            return std::nullopt;
        }
    }
    o.hand.maxForceN = static_cast<float>(maxForce);
    o.hand.telemetryHz = hz;
    o.hand.motion.periodS = period;
    o.hand.protocolVersion = static_cast<std::uint8_t>(version);
    o.hand.fingers = static_cast<std::uint8_t>(fingers);
    o.hand.tipOffsetM = static_cast<float>(tipOffsetMm * 1e-3);
    o.hand.tipJitterM = static_cast<float>(tipJitterMm * 1e-3);
    o.baud = static_cast<int>(baud);
    o.seed = static_cast<unsigned>(seed);
    return o;
}

}  // namespace trigrasp::hw::sim
