// The hand link on a thread of its own: a QThread whose event loop runs the
// Session (serial port, timers, protocol) and the teleoperation loop and
// nothing else, at raised priority where the system allows it. The GUI
// thread talks to it without ever waiting on it:
//   - the hand's state comes back as a HandSnapshot through a TripleBuffer
//     (lock-free, nothing allocated per frame), taken by the GUI when it can;
//   - the drag and the mode go in as a LinkInput through another one, read
//     by the link thread before each COMMAND it computes;
//   - the user's actions (connect, stream, emergency stop, disconnect, a new
//     grasp) are posted to the link thread's event queue;
//   - log lines and state changes arrive as queued signals.
// The link never waits for the GUI: a busy slot, a modal dialog or a slow
// paint on the GUI thread changes no deadline of the link.
#pragma once

#include <Eigen/Geometry>
#include <QObject>
#include <QThread>
#include <memory>

#include "hw/link/LinkBackend.h"
#include "hw/link/LinkSnapshot.h"
#include "hw/link/TripleBuffer.h"

namespace trigrasp::hw {

class LinkWorker;

class LinkThread : public QObject {
    Q_OBJECT
public:
    explicit LinkThread(QObject* parent = nullptr);
    /// Closes a running session (ESTOP first when commanding) and joins the
    /// thread: the only call that waits for the link thread.
    ~LinkThread() override;

    /// The grasp to stream; replacing it closes a running session first
    /// (ESTOP when commanding). The loop is used on the link thread only
    /// from here on. nullptr: nothing to stream.
    void setSource(std::shared_ptr<TeleopLoop> loop);
    /// Opens config.port and says HELLO; closed() when it cannot.
    void open(const SessionConfig& config);
    /// The same with the backend makeBackend makes on the link thread (a
    /// DYNAMIXEL bus, say); closed() when it throws or cannot start.
    void open(LinkBackendFactory makeBackend);
    /// ESTOP first when commanding; the port is released.
    void close();
    void stream();
    void emergencyStop();

    /// The mode and (drive mode) the dragged object's displacement, for the
    /// next COMMAND. Lock-free; GUI thread only.
    void setInput(TeleopMode mode, const Eigen::Isometry3d& driven);
    /// Takes the newest snapshot (false: nothing new since the last take).
    /// Lock-free; GUI thread only.
    bool takeSnapshot() { return snapshots_.take(); }
    /// The snapshot taken last.
    const HandSnapshot& snapshot() const { return snapshots_.front(); }

    QThread* linkThread() { return &thread_; }

signals:
    void notice(trigrasp::hw::NoticeLevel level, const QString& text);
    void stateChanged(trigrasp::hw::SessionState state);
    /// Why the forces are withheld, each time the reason changes (empty: they are sent).
    void withheldExplained(const QString& text);
    /// The session ended: it could not open, it was closed, or its grasp was replaced.
    void closed();

private:
    friend class LinkWorker;
    QThread thread_;
    TripleBuffer<HandSnapshot> snapshots_;  ///< produced by the link thread
    TripleBuffer<LinkInput> inputs_;        ///< produced by the GUI thread
    std::uint64_t inputSerial_ = 0;
    LinkWorker* worker_ = nullptr;  ///< lives on thread_
};

}  // namespace trigrasp::hw
