// LinkThread's side on the link thread: owns the Session, feeds it the
// teleoperation loop with the GUI's latest input, publishes snapshots.
#pragma once

#include <QObject>
#include <QTimer>
#include <memory>

#include "hw/link/LinkBackend.h"
#include "hw/link/LinkThread.h"
#include "hw/link/RealtimePriority.h"

namespace trigrasp::hw {

/// The teleoperation loop as the session sees it, with the GUI's newest
/// LinkInput applied before each use (a triple-buffer take: no lock, no allocation).
class InputSource : public CommandSource {
public:
    explicit InputSource(TripleBuffer<LinkInput>& inputs) : inputs_(inputs) {}
    void setLoop(std::shared_ptr<TeleopLoop> loop);
    TeleopLoop* loop() const { return loop_.get(); }

    Floats9 approachTargets() const override;
    void onConnected(const std::array<float, 3>& handMaxForceN) override;
    void onApproach() override;
    QString onSettled(const Telemetry& t) override;
    void beginSettle(const Telemetry& t) override;
    bool settleReady() override;
    QString finishSettle() override;
    Verdict compute(const Telemetry& t, Command& out) override;
    QString explain(const Verdict& v) const override;

private:
    void applyInput();
    void useInput();

    TripleBuffer<LinkInput>& inputs_;
    std::shared_ptr<TeleopLoop> loop_;
};

class LinkWorker : public QObject {
public:
    static constexpr int kPublishMs = 50;  ///< a snapshot at least this often
    static constexpr int kFifoPriority = 20;

    explicit LinkWorker(LinkThread& owner);
    ~LinkWorker() override;

    // Each runs on the link thread (posted there by LinkThread).
    void init();
    void setSource(std::shared_ptr<TeleopLoop> loop);
    void open(const LinkBackendFactory& makeBackend);
    void close();
    void stream();
    void emergencyStop();
    void shutdown();

private:
    void publish();
    void onState(SessionState s);
    void sayPriority();

    LinkThread& owner_;
    InputSource source_;
    std::unique_ptr<LinkBackend> backend_;
    QTimer* timer_ = nullptr;
    PriorityResult priority_;
    Verdict explained_;
    std::uint64_t serial_ = 0;
};

}  // namespace trigrasp::hw
