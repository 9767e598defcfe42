// Test helper: what most session tests stand on, a session against
// trigrasp-handsim started with the test's arguments, the command source it
// asks (fixed forces, or the teleoperation loop made from the arguments
// that follow), and a probe of its notices and states. A test names the
// parts with
//     auto&& [sim, pty, source, session, probe] = SimSession({"--pty"});
//     auto&& [sim, pty, loop, session, probe] =
//         SimRig<TeleopLoop>({"--pty"}, boxGraspSpec(), boxLoad());
// (the rig lives to the end of the test's scope).
#pragma once

#include <QStringList>
#include <utility>

#include "FixedSource.h"
#include "SessionHelpers.h"
#include "SessionProbe.h"
#include "SimProcess.h"
#include "hw/link/Session.h"

template <class Source>
struct SimRig {
    template <class... SourceArgs>
    explicit SimRig(const QStringList& simArgs, SourceArgs&&... sourceArgs)
        : pty(sim.start(simArgs)), source(std::forward<SourceArgs>(sourceArgs)...) {}
    SimProcess sim;
    QString pty;  ///< the simulator's port
    Source source;
    trigrasp::hw::Session session{source};
    SessionProbe probe{session};
};

using SimSession = SimRig<FixedSource>;
