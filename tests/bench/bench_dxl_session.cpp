// DYNAMIXEL backend benchmark over the simulated bus: the real DxlSession
// (event loop, TtyPort, decoder, kinematics, the grasp tracker, GoalPlanner,
// SYNC WRITE) against trigrasp-dxlsim's nine servos, which run on a thread of
// their own at the other end of a pseudo-terminal. Each iteration is one
// frame (from the first with forces on); its time is the session's own: from
// the moment the last status of a SYNC READ was read off the pty to the SYNC
// WRITE written
// (target: median <= 1 ms, docs/dynamixel.md). BM_DxlSyncReadToSyncWrite
// (bench_dxl.cpp) times the same steps without the session and its event
// loop: the baseline of the ratio.
#include <benchmark/benchmark.h>
#include <fcntl.h>
#include <poll.h>
#include <termios.h>
#include <unistd.h>

#include <QCoreApplication>
#include <QEventLoop>
#include <QTimer>
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <thread>
#include <vector>

#include "../hw/BoxGrasp.h"
#include "../hw/ToyHand.h"
#include "FrameTimes.h"
#include "ServosAtGrasp.h"
#include "hw/dxllink/DxlSession.h"
#include "hw/dxlsim/ServoBus.h"
#include "hw/dynamixel/PacketDecoder.h"
#include "hw/teleop/TeleopLoop.h"

using namespace trigrasp::hw;

namespace {

std::uint64_t busUs() {
    return std::uint64_t(std::chrono::duration_cast<std::chrono::microseconds>(
                             std::chrono::steady_clock::now().time_since_epoch())
                             .count());
}

/// trigrasp-dxlsim's servo bus on the master side of a pty, served by a thread.
class SimulatedBus : public dxlsim::ReplySink {
public:
    explicit SimulatedBus(const std::vector<dxlsim::ServoSpec>& specs) : bus_(specs, 10.0, 1193) {
        master_ = posix_openpt(O_RDWR | O_NOCTTY | O_NONBLOCK);
        if (master_ < 0 || grantpt(master_) != 0 || unlockpt(master_) != 0) return;
        path_ = QString::fromLocal8Bit(ptsname(master_));
        keep_ = ::open(ptsname(master_), O_RDWR | O_NOCTTY | O_NONBLOCK);
        termios t{};
        tcgetattr(keep_, &t);
        cfmakeraw(&t);
        tcsetattr(keep_, TCSANOW, &t);
        thread_ = std::thread([this] { run(); });
    }
    ~SimulatedBus() override {
        stop_ = true;
        if (thread_.joinable()) thread_.join();
        if (keep_ >= 0) ::close(keep_);
        if (master_ >= 0) ::close(master_);
    }
    QString path() const { return path_; }
    void reply(const std::uint8_t* b, std::size_t n) override {
        benchmark::DoNotOptimize(::write(master_, b, n));
    }

private:
    void run() {
        dxl::PacketDecoder decoder;
        dxl::Packet packet;
        std::uint8_t in[4096];
        while (!stop_) {
            pollfd p{master_, POLLIN, 0};
            ::poll(&p, 1, 1);
            const ssize_t got = (p.revents & POLLIN) ? ::read(master_, in, sizeof in) : 0;
            const std::uint64_t now = busUs();
            bus_.tick(now);
            for (std::size_t used = 0; got > 0 && used < std::size_t(got);) {
                used += decoder.feed(in + used, std::size_t(got) - used);
                while (decoder.next(packet)) bus_.onPacket(packet, now, *this);
            }
        }
    }
    dxlsim::ServoBus bus_;
    int master_ = -1, keep_ = -1;
    QString path_;
    std::atomic<bool> stop_{false};
    std::thread thread_;
};

void BM_DxlSessionReplyToWrite(benchmark::State& state) {
    if (!QCoreApplication::instance()) {
        static int argc = 1;
        static char name[] = "trigrasp-bench";
        static char* argv[] = {name, nullptr};
        new QCoreApplication(argc, argv);  // the process's, kept to its end
    }
    const ToyHand hand(boxGraspSpec());
    const std::vector<ServoChannel> servos = ToyHand::servos();
    TeleopLoop loop(boxGraspSpec(), boxLoad());
    loop.setMode(TeleopMode::Drive);
    const std::vector<dxlsim::ServoSpec> specs = servosAtGrasp(hand, servos, loop);
    SimulatedBus bus(specs);
    DxlSession session(loop, hand, servos);
    DxlConfig config;
    config.port = bus.path();
    config.baud = 1000000;
    config.rateHz = 200;
    if (!session.start(config)) {
        state.SkipWithError("the session did not start");
        return;
    }
    QEventLoop events;
    double latencyUs = -1.0;
    bool started = false, withForces = false;
    QObject::connect(&session, &DxlSession::frameWritten, [&](const DxlFrame& f) {
        // Timed from the first frame with forces on: every frame after it, with
        // forces or withheld (positions only: the simulated servos have no
        // object to press on, and a tracker that sees the fingertips move
        // under the currents may withhold a frame as slip); both are counted.
        started = started || f.forces;
        if (!started) return;
        withForces = f.forces;
        // The frame's TELEMETRY time is when its last status was read (32-bit microseconds).
        latencyUs = double(std::uint32_t(f.hostUs) - f.measured.tUs);
        events.quit();
    });
    // A bus that stops answering ends the run instead of hanging it: 10 s
    // for the first frame with forces (connected, approached, settled), then
    // 1 s for each next one. One timer, stopped once a frame came, so that
    // it cannot end a later wait.
    QTimer guard;
    guard.setSingleShot(true);
    bool timedOut = false;
    QObject::connect(&guard, &QTimer::timeout, [&] {
        timedOut = true;
        events.quit();
    });
    guard.start(10000);
    events.exec();
    guard.stop();
    if (latencyUs < 0) {
        state.SkipWithError("no frame with forces within 10 s");
        return;
    }
    FrameTimes times(12);  // room for the 2 000 frames
    int forceFrames = 0;
    for (auto _ : state) {
        latencyUs = -1.0;
        timedOut = false;
        guard.start(1000);
        while (latencyUs < 0 && !timedOut) events.exec();
        guard.stop();
        if (latencyUs < 0) {
            state.SkipWithError("no frame for 1 s");
            break;
        }
        state.SetIterationTime(latencyUs * 1e-6);
        times.add(latencyUs);
        forceFrames += withForces ? 1 : 0;
    }
    session.close();
    if (times.empty()) return;
    times.report(state);
    state.counters["force_frames"] = forceFrames;
    state.counters["incomplete_frames"] = double(session.stats().incompleteFrames);
}
// 2 000 frames: 10 s at the session's 200 Hz (a minimum time would count
// only the microseconds each frame takes, and wait for hundreds of seconds).
BENCHMARK(BM_DxlSessionReplyToWrite)
    ->UseManualTime()
    ->Iterations(2000)
    ->Unit(benchmark::kMicrosecond);

}  // namespace
