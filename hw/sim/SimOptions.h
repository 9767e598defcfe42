// Command line of trigrasp-handsim.
#pragma once

#include <optional>
#include <string>

#include "hw/sim/HandModel.h"

namespace trigrasp::hw::sim {

struct SimOptions {
    bool pty = true;
    std::string port;  ///< --port PATH instead of a pty
    std::string link;  ///< --link PATH: symlink to the pty, kept across reconnects
    int baud = 115200;
    HandConfig hand;
    double dropP = 0.0;     ///< per outgoing frame
    double corruptP = 0.0;  ///< per outgoing frame: one bit flipped
    double stallMs = 0.0;   ///< silence (no reading, no sending) once
    double stallAtS = 1.0;  ///< after the first HELLO
    double muteMs = 0.0;    ///< once: the hand sends nothing but still hears the host
    double muteAtS = 1.0;   ///< after the first HELLO
    double noReadMs = 0.0;  ///< once: reads nothing (the host's output backs up) but keeps sending;
                            ///< watchdog paused
    double noReadAtS = 1.0;         ///< after the first HELLO
    double nanTipAtS = 0.0;         ///< after the first HELLO finger 1's x reads NaN; 0 = never
    double disconnectAfterS = 0.0;  ///< after the first HELLO; 0 = never
    double reappearMs = 500.0;
    double quitAfterS = 0.0;  ///< 0 = run until SIGINT/SIGTERM
    unsigned seed = 1;
};

/// Parses argv; on error returns nullopt and sets error (what was expected, what came).
std::optional<SimOptions> parseSimOptions(int argc, char** argv, std::string& error);

const char* simUsage();

}  // namespace trigrasp::hw::sim
