// Hand link benchmarks: host processing from TELEMETRY bytes received to
// COMMAND bytes written to a pseudo-terminal (target: median <= 1 ms), and
// codec throughput. The 60 s line test is hw/tools/throughput-run.sh.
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
#include "BenchPty.h"
#include "FrameTimes.h"
#include "hw/codec/FrameDecoder.h"
#include "hw/teleop/TeleopLoop.h"

using namespace trigrasp::hw;

namespace {

Telemetry turnedTelemetry(const Floats9& tips0, int i) {
    Telemetry t;
    const double a = 0.02 * std::sin(0.01 * i);
    t.tipsM = tips0;
    for (int f = 0; f < 3; ++f) {
        t.tipsM[3 * f] = float(std::cos(a) * tips0[3 * f] - std::sin(a) * tips0[3 * f + 1]);
        t.tipsM[3 * f + 1] = float(std::sin(a) * tips0[3 * f] + std::cos(a) * tips0[3 * f + 1]);
    }
    return t;
}

void BM_HwTelemetryToCommand(benchmark::State& state) {
    TeleopLoop loop(boxGraspSpec(), boxLoad());
    loop.onConnected({10.f, 10.f, 10.f});
    BenchPty pty;
    FrameDecoder decoder;
    const Floats9 tips0 = loop.approachTargets();
    // Telemetry frames prepared up front: the clock starts when their bytes arrive.
    std::vector<std::vector<std::uint8_t>> frames(256);
    for (int i = 0; i < 256; ++i) {
        frames[i].resize(kMaxWireFrame);
        frames[i].resize(encodeFrame(makeTelemetry(turnedTelemetry(tips0, i)), std::uint16_t(i),
                                     frames[i].data()));
    }
    FrameTimes times;
    Command cmd;
    std::uint8_t out[kMaxWireFrame];
    int i = 0, withheld = 0;
    for (auto _ : state) {
        const auto& f = frames[std::size_t(i++ & 255)];
        const auto t0 = std::chrono::steady_clock::now();
        decoder.feed(f.data(), f.size());
        const Verdict v = loop.compute(std::get<Telemetry>(decoder.frame().body), cmd);
        if (v.reason == Withheld::None) {
            cmd.flags = kFlagFeasible;
            const std::size_t n = encodeFrame(makeCommand(cmd), std::uint16_t(i), out);
            benchmark::DoNotOptimize(::write(pty.slave, out, n));
        } else {
            ++withheld;
        }
        times.addSince(t0);
        if ((i & 31) == 0) pty.drain();
    }
    state.counters["withheld"] = withheld;
    times.report(state);
}
BENCHMARK(BM_HwTelemetryToCommand)->MinTime(1.0);

void BM_HwEncodeCommand(benchmark::State& state) {
    Command c;
    for (int k = 0; k < 9; ++k) c.tipsM[k] = c.forcesN[k] = 0.1f * float(k + 1);
    std::uint8_t out[kMaxWireFrame];
    std::uint16_t seq = 0;
    for (auto _ : state) {
        benchmark::DoNotOptimize(encodeFrame(makeCommand(c), seq++, out));
        benchmark::ClobberMemory();
    }
    state.SetBytesProcessed(std::int64_t(state.iterations()) * std::int64_t(kStreamWireBytes));
    state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_HwEncodeCommand);

void BM_HwDecodeStream(benchmark::State& state) {
    std::vector<std::uint8_t> stream;
    Telemetry t;
    for (int k = 0; k < 9; ++k) t.tipsM[k] = t.forcesN[k] = 0.1f * float(k + 1);
    for (int i = 0; i < 1000; ++i) {
        std::uint8_t buf[kMaxWireFrame];
        const std::size_t n = encodeFrame(makeTelemetry(t), std::uint16_t(i), buf);
        stream.insert(stream.end(), buf, buf + n);
    }
    FrameDecoder d;
    for (auto _ : state) {
        const std::uint8_t* p = stream.data();
        std::size_t left = stream.size();
        while (left > 0) {
            const std::size_t used = d.feed(p, left);
            p += used;
            left -= used;
        }
        benchmark::DoNotOptimize(d.stats().frames);
    }
    state.SetBytesProcessed(std::int64_t(state.iterations()) * std::int64_t(stream.size()));
    state.SetItemsProcessed(std::int64_t(state.iterations()) * 1000);
}
BENCHMARK(BM_HwDecodeStream);

}  // namespace
