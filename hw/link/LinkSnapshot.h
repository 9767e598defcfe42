// What the hand link thread and the GUI thread hand each other through
// TripleBuffer: plain fixed-size data, copied whole, never allocated.
#pragma once

#include <array>
#include <cstdint>

#include "hw/codec/Messages.h"
#include "hw/link/CommandSource.h"
#include "hw/link/Session.h"
#include "hw/teleop/TeleopLoop.h"

namespace trigrasp::hw {

/// The link's counters as the GUI shows them and `trigrasp --duration` prints them.
struct LinkCounters {
    std::uint64_t framesSent = 0, commandsSent = 0, heartbeatsSent = 0, hellosSent = 0,
                  estopsSent = 0;
    std::uint64_t framesReceived = 0, telemetryReceived = 0, telemetryRefused = 0, lost = 0;
    std::uint64_t crcErrors = 0, badFrames = 0, commandsWithheld = 0, commandsSkipped = 0;
    std::uint64_t reconnects = 0, handWatchdogTrips = 0;
    double latencyMedianUs = 0.0,
           latencyMaxUs = 0.0;  ///< TELEMETRY received -> COMMAND with forces written
    std::uint64_t sendGaps = 0, sendLate = 0;  ///< gaps between frames sent; those over 50 ms
    std::uint64_t sendGapP50Ms = 0, sendGapP90Ms = 0, sendGapP99Ms = 0, sendGapMaxUs = 0;
};

/// Which protocol the link speaks.
enum class LinkBackendKind : std::uint8_t {
    TriGrasp,   ///< a hand with its own controller (docs/protocol.md)
    Dynamixel,  ///< a bus of DYNAMIXEL servos (docs/dynamixel.md)
};

/// The link thread's view of the hand, published after each TELEMETRY (or
/// SYNC READ), each state change and at least every 50 ms.
struct HandSnapshot {
    std::uint64_t serial = 0;  ///< publications so far (0: none yet)
    bool sessionOpen = false;  ///< a session exists (Connect was pressed and it opened)
    LinkBackendKind backend = LinkBackendKind::TriGrasp;
    SessionState state = SessionState::Closed;
    bool commanding = false;
    bool heldAfterLoss = false;
    int rateHz = 0;
    std::uint64_t telemetryCount = 0;  ///< TELEMETRY frames taken (a new one: the count changed)
    std::int64_t telemetryUs =
        0;                ///< monotonicUs() when the last one came; 0: none in this session
    Telemetry telemetry;  ///< the last one with finite fingertips (status: of the very last)
    Verdict withheld;
    std::array<float, 3> maxForceN{};
    std::uint8_t nameLen = 0;
    std::array<char, kMaxHandName> name{};  ///< UTF-8, not terminated
    /// Follow hand: the object displacement the fingertips imply (row-major rotation, metres).
    bool hasDisplacement = false;
    std::array<double, 9> rotation{};
    std::array<double, 3> translation{};
    LinkCounters counters;
    int priorityKind = -1;  ///< PriorityResult::Kind of the link thread; -1 before it was raised
    int priorityValue = 0;  ///< its SCHED_FIFO priority or nice value
};

/// From the GUI to the link thread: what the user's drag and mode choice say.
struct LinkInput {
    std::uint64_t serial = 0;  ///< written so far (0: nothing yet)
    TeleopMode mode = TeleopMode::FollowHand;
    bool hasDriven = false;
    std::array<double, 16>
        driven{};  ///< drive mode: objectNow = driven * objectInitial, column-major 4x4
};

}  // namespace trigrasp::hw
