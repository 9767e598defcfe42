// Test helper: records a session's notices and state changes with times.
#pragma once

#include <QList>
#include <QObject>
#include <QPair>
#include <QStringList>

#include "hw/link/Clock.h"
#include "hw/link/Session.h"

struct SessionProbe {
    explicit SessionProbe(trigrasp::hw::Session& s) {
        c_[0] =
            QObject::connect(&s, &trigrasp::hw::Session::notice,
                             [this](trigrasp::hw::NoticeLevel, const QString& t) { notices << t; });
        c_[1] = QObject::connect(&s, &trigrasp::hw::Session::stateChanged,
                                 [this](trigrasp::hw::SessionState st) {
                                     states.append({st, trigrasp::hw::monotonicUs()});
                                 });
        c_[2] = QObject::connect(
            &s, &trigrasp::hw::Session::telemetryReceived,
            [this](const trigrasp::hw::Telemetry&, qint64 at) { lastTelemetryUs = at; });
    }
    ~SessionProbe() {
        for (auto& c : c_) QObject::disconnect(c);
    }
    SessionProbe(const SessionProbe&) = delete;
    SessionProbe& operator=(const SessionProbe&) = delete;
    bool said(const QString& part) const {
        for (const QString& n : notices)
            if (n.contains(part)) return true;
        return false;
    }
    /// Time of the first entry into s at or after fromUs, or -1.
    qint64 enteredAt(trigrasp::hw::SessionState s, qint64 fromUs = 0) const {
        for (const auto& p : states)
            if (p.first == s && p.second >= fromUs) return p.second;
        return -1;
    }
    QStringList notices;
    QList<QPair<trigrasp::hw::SessionState, qint64>> states;
    qint64 lastTelemetryUs = 0;

private:
    QMetaObject::Connection c_[3];
};
