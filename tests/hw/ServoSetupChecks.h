// Test helper: what trigrasp-dxlsim's counters say of every run that
// connects the nine servos the safe way: each pinged, no goal before the
// setup, torque never on without the watchdog, no goal current over its
// limit. After a failed check the caller returns (QTest::currentTestFailed).
#pragma once

#include <QMap>
#include <QString>
#include <QTest>

inline void compareSafeServoSetup(const QMap<QString, qint64>& c) {
    QCOMPARE(c.value("pings"), 9);
    QCOMPARE(c.value("goals_before_setup"), 0);
    QCOMPARE(c.value("torque_on_without_watchdog"), 0);
    QCOMPARE(c.value("goal_current_over_limit"), 0);
}
