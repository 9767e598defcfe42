// DYNAMIXEL backend benchmark: from the bytes of a SYNC READ's nine status
// packets received to the SYNC WRITE's bytes written to a pseudo-terminal
// (target: median <= 1 ms): decode, forward kinematics, the grasp tracker,
// inverse kinematics, J^T ff, encode. The statuses come from trigrasp-dxlsim's
// servos; the hand is the tests' nine-joint toy hand. Compare with
// BM_HwTelemetryToCommand (the TriGrasp backend's same path) in the same run.
#include <benchmark/benchmark.h>
#include <fcntl.h>
#include <termios.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <vector>

#include "../hw/BoxGrasp.h"
#include "../hw/ToyHand.h"
#include "BenchPty.h"
#include "FrameTimes.h"
#include "ServosAtGrasp.h"
#include "hw/dxllink/GoalPlanner.h"
#include "hw/dxlsim/ServoBus.h"
#include "hw/dynamixel/Packet.h"
#include "hw/dynamixel/PacketDecoder.h"
#include "hw/teleop/TeleopLoop.h"

using namespace trigrasp::hw;

namespace {

class Collect : public dxlsim::ReplySink {
public:
    void reply(const std::uint8_t* b, std::size_t n) override {
        bytes.insert(bytes.end(), b, b + n);
    }
    std::vector<std::uint8_t> bytes;
};

void BM_DxlSyncReadToSyncWrite(benchmark::State& state) {
    TeleopLoop loop(boxGraspSpec(), boxLoad());
    loop.setMode(TeleopMode::Drive);
    const ToyHand hand(boxGraspSpec());
    const std::vector<ServoChannel> servos = ToyHand::servos();
    GoalPlanner planner(servos, hand);
    std::uint16_t limits[9];
    std::fill(limits, limits + 9, std::uint16_t(1193));
    planner.setCurrentLimits(limits);
    // The servos at the grasp, torque on; replies for frames with the object turning a little.
    const std::vector<dxlsim::ServoSpec> specs = servosAtGrasp(hand, servos, loop);
    dxlsim::ServoBus bus(specs, 10.0, 1193);
    std::uint8_t ids[9];
    for (int i = 0; i < 9; ++i) ids[i] = std::uint8_t(i + 1);
    std::vector<std::vector<std::uint8_t>> replies(64);
    {
        std::uint8_t out[dxl::kMaxWirePacket];
        dxl::PacketDecoder d;
        dxl::Packet p;
        const std::size_t n = dxl::encodeSyncRead(dxl::kFrameReadAddress, dxl::kFrameReadLength,
                                                  ids, 9, out, sizeof out);
        d.feed(out, n);
        d.next(p);
        for (auto& r : replies) {
            Collect c;
            bus.onPacket(p, 0, c);
            r = c.bytes;
        }
    }
    BenchPty pty;
    dxl::PacketDecoder decoder;
    dxl::Packet packet;
    std::array<std::int32_t, 9> ticks{};
    std::array<double, 9> q{};
    trigrasp::grasp::Triple tips, targets, forces;
    Telemetry tel;
    Command cmd;
    JointGoals goals;
    FrameTimes times;
    std::uint8_t records[9 * 19];
    std::uint8_t out[dxl::kMaxWirePacket];
    int i = 0, withheld = 0;
    bool settled = false;
    for (auto _ : state) {
        const auto& r = replies[std::size_t(i++ & 63)];
        const auto t0 = std::chrono::steady_clock::now();
        decoder.feed(r.data(), r.size());
        int got = 0;
        while (decoder.next(packet))
            ticks[std::size_t(got++)] = std::int32_t(dxl::getU32(packet.data() + 6));
        planner.jointsFromTicks(ticks.data(), q.data());
        hand.fingertips(q.data(), tips);
        for (int j = 0; j < 9; ++j)
            tel.tipsM[std::size_t(j)] = float(tips[std::size_t(j / 3)][j % 3]);
        if (!settled) {
            loop.onSettled(tel);  // once: the grasp taken where the tips are
            settled = true;
        }
        const Verdict v = loop.compute(tel, cmd);
        for (int j = 0; j < 3; ++j) {
            targets[j] =
                trigrasp::grasp::Vec3(cmd.tipsM[3 * j], cmd.tipsM[3 * j + 1], cmd.tipsM[3 * j + 2]);
            forces[j] = trigrasp::grasp::Vec3(cmd.forcesN[3 * j], cmd.forcesN[3 * j + 1],
                                              cmd.forcesN[3 * j + 2]);
        }
        if (v.reason != Withheld::None) ++withheld;
        planner.plan(q.data(), targets, v.reason == Withheld::None ? &forces : nullptr, goals);
        for (int k = 0; k < 9; ++k) {
            std::uint8_t* rec = records + 19 * k;
            std::fill(rec, rec + 19, std::uint8_t(0));
            rec[0] = ids[k];
            dxl::putU16(rec + 1, std::uint16_t(goals.currentUnits[std::size_t(k)]));
            dxl::putU32(rec + 15, std::uint32_t(goals.positionTicks[std::size_t(k)]));
        }
        const std::size_t n = dxl::encodeSyncWrite(dxl::kFrameWriteAddress, dxl::kFrameWriteLength,
                                                   records, 9, out, sizeof out);
        benchmark::DoNotOptimize(::write(pty.slave, out, n));
        times.addSince(t0);
        if ((i & 31) == 0) pty.drain();
    }
    times.report(state);
    state.counters["withheld"] = withheld;
}
BENCHMARK(BM_DxlSyncReadToSyncWrite)->MinTime(1.0);

void BM_DxlDecodeStatuses(benchmark::State& state) {
    std::vector<std::uint8_t> stream;
    std::uint8_t data[10] = {1, 0, 0, 0, 0, 0, 0, 8, 0, 0};
    for (int i = 0; i < 900; ++i) {
        std::uint8_t buf[64];
        const std::size_t n =
            dxl::encodeStatus(std::uint8_t(1 + i % 9), 0, data, 10, buf, sizeof buf);
        stream.insert(stream.end(), buf, buf + n);
    }
    dxl::PacketDecoder d;
    dxl::Packet p;
    for (auto _ : state) {
        std::size_t used = 0;
        while (used < stream.size()) {
            used += d.feed(stream.data() + used, stream.size() - used);
            while (d.next(p)) benchmark::DoNotOptimize(p.id);
        }
    }
    state.SetBytesProcessed(std::int64_t(state.iterations()) * std::int64_t(stream.size()));
    state.SetItemsProcessed(std::int64_t(state.iterations()) * 900);
}
BENCHMARK(BM_DxlDecodeStatuses);

}  // namespace
