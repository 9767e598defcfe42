// What the hand link thread runs: one backend's session, made, driven, read
// and destroyed on the link thread only. SessionBackend is the TriGrasp
// protocol's Session (docs/protocol.md); hw/dxlhand's DxlBackend drives a
// DYNAMIXEL servo bus (docs/dynamixel.md). Destroying a backend stops the
// hand (ESTOP, or goal current 0 and torque off) and releases the port.
#pragma once

#include <QObject>
#include <QString>
#include <functional>
#include <memory>

#include "hw/link/LinkSnapshot.h"

namespace trigrasp::hw {

class LinkBackend : public QObject {
    Q_OBJECT
public:
    using QObject::QObject;

    /// Opens the port and begins connecting; false (said by notice()) when it cannot.
    virtual bool start() = 0;
    /// From holding: the approach, then forces.
    virtual void stream() = 0;
    virtual void emergencyStop() = 0;
    /// The session's part of the snapshot: everything but serial,
    /// sessionOpen, the displacement and the priority. Allocates nothing.
    virtual void fill(HandSnapshot& s) const = 0;

signals:
    void notice(trigrasp::hw::NoticeLevel level, const QString& text);
    void stateChanged(trigrasp::hw::SessionState state);
    /// A new measurement of the hand came in (a TELEMETRY, a whole SYNC READ).
    void measured();
};

/// Makes a backend on the link thread for the loop's grasp, fed by source
/// (which applies the GUI's newest input before each use). May throw
/// std::exception, whose message is shown.
using LinkBackendFactory =
    std::function<std::unique_ptr<LinkBackend>(CommandSource& source, const TeleopLoop& loop)>;

}  // namespace trigrasp::hw
