// Helpers of the session tests (tst_hw_session*.cpp): a session's
// configuration and running the event loop for a while.
#pragma once

#include <QElapsedTimer>
#include <QString>
#include <QTest>

#include "hw/link/Session.h"

inline trigrasp::hw::SessionConfig configFor(const QString& port, int rateHz = 100,
                                             int baud = 115200) {
    trigrasp::hw::SessionConfig c;
    c.port = port;
    c.rateHz = rateHz;
    c.baud = baud;
    return c;
}

/// PORT's configuration for a session that connects and holds (heartbeats
/// only) until it is asked to stream.
inline trigrasp::hw::SessionConfig holdingConfigFor(const QString& port) {
    trigrasp::hw::SessionConfig c = configFor(port);
    c.streamOnConnect = false;
    return c;
}

inline void runFor(int ms) {
    QElapsedTimer t;
    t.start();
    while (t.elapsed() < ms) QTest::qWait(5);
}
