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

inline void runFor(int ms) {
    QElapsedTimer t;
    t.start();
    while (t.elapsed() < ms) QTest::qWait(5);
}
