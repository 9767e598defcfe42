// Benchmarks of the grasp-quality measures (issue 23 target:
// BM_QualityEpsilonL1 <= 50 us at m = 8) and of synthesis over a mesh's
// surface samples (2000 samples of a 100k-triangle mesh <= 10 s on 2 cores,
// measured by trigrasp-cli synthesize; here a smaller run to follow the trend).
#include <benchmark/benchmark.h>

#include <cmath>
#include <numbers>
#include <random>

#include "quality/Synthesis.h"
#include "quality/WrenchSpace.h"

using namespace trigrasp::quality;

namespace {

// Three contacts on a unit sphere roughly 120 degrees apart, normals towards
// the centre with a small tilt: force closure, a typical grasp.
std::vector<WrenchGrasp> benchGrasps(int edges) {
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> u(-0.2, 0.2);
    std::vector<WrenchGrasp> out;
    for (int s = 0; s < 64; ++s) {
        WrenchGrasp g;
        g.edges = edges;
        g.mu = 0.5;
        for (int i = 0; i < 3; ++i) {
            const double a = 2.0 * std::numbers::pi * i / 3 + u(rng);
            const Vec3 p(std::cos(a), std::sin(a), u(rng));
            g.contacts[i] = {p, (-p + Vec3(u(rng), u(rng), u(rng))).normalized()};
        }
        out.push_back(g);
    }
    return out;
}

/// WHICH measures of the bench grasps with EDGES cone edges, one grasp a
/// frame, in turn.
void evaluateInTurn(benchmark::State& state, int edges, const MeasureSet& which) {
    const auto grasps = benchGrasps(edges);
    WrenchSpace space;
    std::size_t i = 0;
    for (auto _ : state) {
        benchmark::DoNotOptimize(space.evaluate(grasps[i], which));
        i = (i + 1) % grasps.size();
    }
}

void BM_QualityEpsilonL1(benchmark::State& state) {
    evaluateInTurn(state, static_cast<int>(state.range(0)), {true, false, false, false});
}
BENCHMARK(BM_QualityEpsilonL1)
    ->Arg(4)
    ->Arg(8)
    ->Arg(16)
    ->Arg(32)
    ->Arg(64)
    ->Unit(benchmark::kMicrosecond);

void BM_QualityEpsilonLinf(benchmark::State& state) {
    evaluateInTurn(state, static_cast<int>(state.range(0)), {false, true, false, false});
}
BENCHMARK(BM_QualityEpsilonLinf)->Arg(4)->Arg(8)->Unit(benchmark::kMicrosecond);

void BM_QualityAll(benchmark::State& state) { evaluateInTurn(state, kDefaultEdges, {}); }
BENCHMARK(BM_QualityAll)->Unit(benchmark::kMicrosecond);

// Synthesis over N samples of a unit sphere (area-weighted points of an
// icosphere-like surface drawn directly on the sphere), 2 threads.
void BM_QualitySynthesisSphere(benchmark::State& state) {
    const int n = static_cast<int>(state.range(0));
    std::mt19937_64 rng(9);
    std::normal_distribution<double> g;
    std::vector<SurfacePoint> samples;
    for (int s = 0; s < n; ++s) {
        const Vec3 p = Vec3(g(rng), g(rng), g(rng)).normalized();
        samples.push_back({p, -p, 0});
    }
    SynthesisOptions o;
    o.threads = 2;
    o.mu = 0.5;
    for (auto _ : state) benchmark::DoNotOptimize(synthesize(samples, o));
}
BENCHMARK(BM_QualitySynthesisSphere)->Arg(200)->Arg(500)->Unit(benchmark::kMillisecond);

}  // namespace
