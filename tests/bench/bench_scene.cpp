// Scene benchmarks: a collision query on a 100k-triangle object (target
// <= 2 ms; exact method, and Bullet's narrowphase as the reference), and loading a 1M-triangle
// binary STL against assimp's own ReadFile of the same file (target ratio <= 1.5).
#include <LinearMath/btAlignedAllocator.h>
#include <assimp/scene.h>
#include <benchmark/benchmark.h>

#include <assimp/Importer.hpp>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <numbers>

#include "../scene/TestMeshes.h"
#include "scene/CollisionWorld.h"
#include "scene/MassProperties.h"
#include "scene/MeshCleanup.h"
#include "scene/MeshLoader.h"
#include "scene/RayPicker.h"

namespace {

using namespace trigrasp::scene;

/// A closed bumpy UV sphere (radius 4 cm +- 2 mm) with 2 n (rings - 1) triangles.
RawMesh bumpySphere(int n, int rings) {
    auto radius = [](double phi, double a) {
        return 0.04 + 0.002 * std::sin(7 * a) * std::sin(5 * phi);
    };
    const test::Soup s = test::uvSurface(radius, 0.04, n, rings);
    return RawMesh{s.v, s.t};
}

std::atomic<long> bulletAllocations{0};
void* countingAlloc(size_t size) {
    ++bulletAllocations;
    return std::malloc(size);
}
void countingFree(void* p) { std::free(p); }

/// CollisionMethod::Exact (the default), or with state.range(0) == 1 the
/// all-Bullet reference method in the same run.
void BM_CollisionQuery100k(benchmark::State& state) {
    btAlignedAllocSetCustom(countingAlloc, countingFree);
    CleanupReport report;
    auto mesh = std::make_shared<TriangleMesh>(cleanupMesh(bumpySphere(224, 224), report));
    for (auto& v : mesh->vertices) v.z() += 0.042;  // resting on the table
    finishMesh(*mesh);
    auto bullet = std::make_shared<BulletMesh>(mesh);
    Scene scene;
    const auto contacts =
        autoPlaceContacts(RayPicker(bullet), computeMassProperties(*mesh).centerOfMass,
                          Eigen::Vector3d::UnitZ(), 0.1);
    for (int k = 0; k < 3; ++k) scene.contacts[k] = contacts[k];
    BoxDesc box;
    box.worldFromBox.translation() = Eigen::Vector3d(0.2, 0.0, 0.05);
    scene.environment.boxes.push_back(box);
    CollisionSettings settings;
    settings.method = state.range(0) == 1 ? CollisionMethod::Bullet : CollisionMethod::Exact;
    CollisionWorld world(bullet, scene.environment, scene.fingers, settings);
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    world.query(pose, fingerPoses(scene, pose));  // first query creates Bullet's pair algorithms
    long pairs = 0, step = 0;
    const long before = bulletAllocations.load();
    for (auto _ : state) {
        // A live drag: the object and its fingers move a little every frame.
        const double s = 0.002 * std::sin(0.01 * static_cast<double>(step++));
        pose.translation() = Eigen::Vector3d(s, -s, 0.0);
        pose.linear() = Eigen::AngleAxisd(20 * s, Eigen::Vector3d::UnitZ()).toRotationMatrix();
        pairs += static_cast<long>(world.query(pose, fingerPoses(scene, pose)).size());
    }
    state.counters["triangles"] = static_cast<double>(mesh->triangles.size());
    state.counters["pairs_per_query"] =
        static_cast<double>(pairs) / static_cast<double>(state.iterations());
    state.counters["bullet_allocs_per_query"] =
        static_cast<double>(bulletAllocations.load() - before) /
        static_cast<double>(state.iterations());
}
BENCHMARK(BM_CollisionQuery100k)->ArgName("bullet")->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

/// A 1M-triangle binary STL written once into the temporary directory.
const std::string& millionTriangleStl() {
    static const std::string path = [] {
        const std::string p =
            (std::filesystem::temp_directory_path() / "trigrasp-bench-1m.stl").string();
        const RawMesh m = bumpySphere(708, 707);  // 2 * 708 * 706 = 999,696 triangles
        std::ofstream f(p, std::ios::binary);
        char header[80] = "TriGrasp benchmark sphere";
        f.write(header, 80);
        const auto count = static_cast<std::uint32_t>(m.triangles.size());
        f.write(reinterpret_cast<const char*>(&count), 4);
        for (const auto& t : m.triangles) {
            float rec[12] = {};
            for (int c = 0; c < 3; ++c)
                for (int k = 0; k < 3; ++k)
                    rec[3 + 3 * c + k] = static_cast<float>(m.positions[t[c]][k]);
            f.write(reinterpret_cast<const char*>(rec), 48);
            f.write("\0\0", 2);
        }
        return p;
    }();
    return path;
}

void BM_AssimpReadFile1M(benchmark::State& state) {
    const std::string& path = millionTriangleStl();
    for (auto _ : state) {
        Assimp::Importer importer;
        const aiScene* s = importer.ReadFile(path, 0);
        benchmark::DoNotOptimize(s);
        if (!s) state.SkipWithError("assimp could not read the benchmark file");
    }
}
BENCHMARK(BM_AssimpReadFile1M)->Unit(benchmark::kMillisecond)->Iterations(5);

void BM_LoadMesh1M(benchmark::State& state) {
    const std::string& path = millionTriangleStl();
    std::size_t triangles = 0;
    for (auto _ : state) {
        const auto r = loadMesh(path, Units::Metre);
        triangles = r.mesh->triangles.size();
    }
    state.counters["triangles"] = static_cast<double>(triangles);
}
BENCHMARK(BM_LoadMesh1M)->Unit(benchmark::kMillisecond)->Iterations(5);

}  // namespace
