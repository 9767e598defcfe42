// Benchmarks of the fingertip-force pipeline: the closed-form update against
// the same results through generic dense methods, the full optimum and the
// initial grasp (issue 3 targets: update <= 150 ns, >= 10x dense, >= 1000x full,
// the full optimum started without the closed-form answer).
#include <benchmark/benchmark.h>

#include <Eigen/Geometry>
#include <Eigen/QR>
#include <Eigen/SVD>
#include <algorithm>

#include "BenchFrames.h"
#include "grasp/FullOptimum.h"
#include "grasp/GraspModel.h"
#include "grasp/GraspTracker.h"
#include "grasp/InitialGraspSolver.h"

using namespace trigrasp::grasp;
using trigrasp::bench::benchSpec;
using trigrasp::bench::Frames;
using trigrasp::bench::frames;

namespace {

void BM_TrackerUpdate(benchmark::State& state) {
    const GraspTracker t(benchSpec());
    const Frames f = frames(t);
    ForceSolution out;
    size_t i = 0;
    for (auto _ : state) {
        t.update(f.tips[i], f.wrenches[i], out);
        benchmark::DoNotOptimize(out);
        i = (i + 1) % f.tips.size();
    }
}
BENCHMARK(BM_TrackerUpdate);

/// The same step through generic dense methods: SVD pseudo-inverse of W,
/// SVD rotation fit (Kabsch), and a bisection search for k.
void denseUpdate(const GraspTracker& t, const Triple& tips, const Wrench& w, Triple& ff,
                 double& kOut) {
    const Eigen::MatrixXd wm = graspMatrix(tips);
    const Eigen::VectorXd fm =
        wm.jacobiSvd(Eigen::ComputeThinU | Eigen::ComputeThinV).solve(Eigen::VectorXd(w));
    Eigen::Matrix3d h = Eigen::Matrix3d::Zero();
    const Triple& t0 = t.tipsInitial();
    const Vec3 c0 = (t0[0] + t0[1] + t0[2]) / 3, c1 = (tips[0] + tips[1] + tips[2]) / 3;
    for (int j = 0; j < 3; ++j) h += (tips[j] - c1) * (t0[j] - c0).transpose();
    Eigen::JacobiSVD<Eigen::Matrix3d> svd(h, Eigen::ComputeFullU | Eigen::ComputeFullV);
    Mat3 d = Mat3::Identity();
    d(2, 2) = (svd.matrixU() * svd.matrixV().transpose()).determinant() < 0 ? -1 : 1;
    const Mat3 r = svd.matrixU() * d * svd.matrixV().transpose();
    const Triple fg = internalForces(nullBasis(tips), t.initial().lambda);
    const double mu = t.spec().friction.safetyFactor * t.spec().friction.mu0;
    auto ok = [&](double k) {
        for (int j = 0; j < 3; ++j)
            if (coneMargin(fm.segment<3>(3 * j) + k * fg[j], r * t.spec().contacts[j].normalInward,
                           mu) < 0)
                return false;
        return true;
    };
    double lo = 0, hi = 1;
    while (!ok(hi) && hi < 1e12) hi *= 2;
    if (ok(0)) hi = 0;
    for (int it = 0; it < 60 && hi > 0; ++it) (ok(0.5 * (lo + hi)) ? hi : lo) = 0.5 * (lo + hi);
    for (int j = 0; j < 3; ++j) ff[j] = fm.segment<3>(3 * j) + hi * fg[j];
    kOut = hi;
}

void BM_TrackerUpdateDense(benchmark::State& state) {
    const GraspTracker t(benchSpec());
    const Frames f = frames(t);
    Triple ff;
    double k = 0;
    size_t i = 0;
    for (auto _ : state) {
        denseUpdate(t, f.tips[i], f.wrenches[i], ff, k);
        benchmark::DoNotOptimize(ff);
        i = (i + 1) % f.tips.size();
    }
}
BENCHMARK(BM_TrackerUpdateDense);

// The full optimum as a user of it runs it: without the closed-form answer.
// The start is the initial grasp's lambda direction scaled so that the
// internal force is as large as the largest manipulation force (|N lambda0|
// = 1), a guess that needs no k; SLSQP starts from it whether or not it is
// feasible. The closed-form update is used only to get fm and the normals
// (outside the timed loop). Counters: how many solves converged and the
// mean number of NLopt evaluations.
void BM_FullOptimumNlopt(benchmark::State& state) {
    const GraspTracker t(benchSpec());
    const Frames f = frames(t);
    const double mu = t.spec().friction.safetyFactor * t.spec().friction.mu0;
    std::vector<ForceSolution> sols(f.tips.size());
    std::vector<Vec3> starts(f.tips.size());
    for (size_t i = 0; i < f.tips.size(); ++i) {
        t.update(f.tips[i], f.wrenches[i], sols[i]);
        double scale = 0;
        for (const Vec3& fm : sols[i].manipulationForce) scale = std::max(scale, fm.norm());
        starts[i] = scale * t.initial().lambda;
    }
    size_t i = 0;
    double converged = 0, evaluations = 0;
    for (auto _ : state) {
        const auto& s = sols[i];
        auto r = fullOptimum(f.tips[i], s.manipulationForce, s.normals, mu, starts[i]);
        benchmark::DoNotOptimize(r);
        converged += r.converged;
        evaluations += r.evaluations;
        i = (i + 1) % f.tips.size();
    }
    state.counters["converged"] = benchmark::Counter(converged, benchmark::Counter::kAvgIterations);
    state.counters["evals"] = benchmark::Counter(evaluations, benchmark::Counter::kAvgIterations);
}
BENCHMARK(BM_FullOptimumNlopt);

void BM_InitialGrasp(benchmark::State& state) {
    const GraspSpec spec = benchSpec();
    for (auto _ : state) {
        GraspTracker t(spec);
        benchmark::DoNotOptimize(t.initial());
    }
}
BENCHMARK(BM_InitialGrasp);

/// The baseline: the NLopt SLSQP solve alone (max-margin SLSQP, five SLSQP
/// starts of eqs 8-11) that the fast solver replaced; it leaves out the
/// tracker's other work, so the ratio to BM_InitialGrasp is a lower bound.
void BM_InitialGraspNlopt(benchmark::State& state) {
    const GraspSpec spec = benchSpec();
    const Triple p = contactPositions(spec), n = validatedNormals(spec);
    for (auto _ : state) {
        const InitialGrasp ig = solveInitialGraspNlopt(p, n, spec.friction);
        benchmark::DoNotOptimize(ig);
    }
}
BENCHMARK(BM_InitialGraspNlopt);

}  // namespace
