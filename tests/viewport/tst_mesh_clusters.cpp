// The cluster culling of the renderer (widgets/viewport/MeshClusters): the
// clusters partition the triangles, a cluster rejected for an eye has every
// triangle facing away from that eye, and on a closed mesh seen from outside
// a good part of the mesh is rejected.
#include <Eigen/Geometry>
#include <QtTest>
#include <algorithm>
#include <array>
#include <random>

#include "scene/MeshLoader.h"
#include "viewport/MeshClusters.h"

using namespace trigrasp;

namespace {

struct Input {
    std::vector<Eigen::Vector3f> positions;
    std::vector<std::uint32_t> indices;
    bool watertight = false;
    Eigen::Vector3d centre;
    double radius = 0.0;
};

Input fromAsset(const char* name) {
    const auto r = scene::loadMesh(std::string(TRIGRASP_SOURCE_DIR "/assets/meshes/") + name,
                                   scene::Units::Auto);
    Input in;
    for (const auto& v : r.mesh->vertices) in.positions.push_back(v.cast<float>());
    for (const auto& t : r.mesh->triangles) in.indices.insert(in.indices.end(), {t[0], t[1], t[2]});
    in.watertight = r.mesh->watertight;
    in.centre = 0.5 * (r.mesh->boundsMin + r.mesh->boundsMax);
    in.radius = 0.5 * r.mesh->diagonal();
    return in;
}

std::vector<std::array<std::uint32_t, 3>> sortedTriangles(const std::vector<std::uint32_t>& idx) {
    std::vector<std::array<std::uint32_t, 3>> t(idx.size() / 3);
    for (std::size_t i = 0; i < t.size(); ++i) t[i] = {idx[3 * i], idx[3 * i + 1], idx[3 * i + 2]};
    std::sort(t.begin(), t.end());
    return t;
}

/// n·(eye - a) for triangle (a, b, c), n = (b - a) x (c - a), in double.
double facing(const Input& in, const std::uint32_t* tri, const Eigen::Vector3d& eye) {
    const Eigen::Vector3d a = in.positions[tri[0]].cast<double>(),
                          b = in.positions[tri[1]].cast<double>(),
                          c = in.positions[tri[2]].cast<double>();
    return (b - a).cross(c - a).dot(eye - a);
}

}  // namespace

class MeshClustersTest : public QObject {
    Q_OBJECT

private slots:
    void partitionsTheTriangles_data() {
        QTest::addColumn<QString>("asset");
        for (const char* a : {"box.stl", "bracket.off", "can.obj", "mug.gltf", "screwdriver.glb",
                              "sphere.ply", "torus.stl"})
            QTest::newRow(a) << QString::fromLatin1(a);
    }
    void partitionsTheTriangles() {
        QFETCH(QString, asset);
        const Input in = fromAsset(qPrintable(asset));
        const int maxTriangles = 100;
        const widgets::ClusteredMesh c =
            widgets::clusterTriangles(in.positions, in.indices, maxTriangles);
        QCOMPARE(c.indices.size(), in.indices.size());
        QVERIFY(sortedTriangles(c.indices) ==
                sortedTriangles(in.indices));  // same triangles, same winding
        std::uint32_t next = 0;
        for (const auto& cl : c.clusters) {
            QCOMPARE(cl.firstIndex, next);
            QVERIFY(cl.indexCount > 0 && cl.indexCount % 3 == 0);
            QVERIFY(cl.indexCount <= 3u * maxTriangles);
            next += cl.indexCount;
            // The sphere holds every vertex of the cluster.
            for (std::uint32_t i = cl.firstIndex; i < cl.firstIndex + cl.indexCount; ++i)
                QVERIFY((in.positions[c.indices[i]] - cl.centre).norm() <= cl.radius);
        }
        QCOMPARE(std::size_t(next), in.indices.size());
    }

    void rejectedClustersFaceAway_data() { partitionsTheTriangles_data(); }
    void rejectedClustersFaceAway() {
        QFETCH(QString, asset);
        const Input in = fromAsset(qPrintable(asset));
        const widgets::ClusteredMesh c = widgets::clusterTriangles(in.positions, in.indices);
        std::mt19937 rng(7);
        std::normal_distribution<double> gauss;
        std::uniform_real_distribution<double> dist(0.05, 20.0);
        std::size_t rejected = 0, checked = 0;
        for (int e = 0; e < 300; ++e) {
            // Eyes all around, from inside the bounding sphere to far away.
            const Eigen::Vector3d dir =
                Eigen::Vector3d(gauss(rng), gauss(rng), gauss(rng)).normalized();
            const Eigen::Vector3d eye = in.centre + dir * in.radius * dist(rng);
            for (const auto& cl : c.clusters) {
                if (!widgets::clusterFacesAway(cl, eye.cast<float>())) continue;
                ++rejected;
                for (std::uint32_t i = cl.firstIndex; i < cl.firstIndex + cl.indexCount;
                     i += 3, ++checked)
                    QVERIFY2(facing(in, &c.indices[i], eye) < 0.0,
                             "a rejected triangle faces the eye");
            }
        }
        // Every asset is seen from far away often enough for some rejection.
        QVERIFY2(rejected > 0 && checked > 0, "no cluster was ever rejected");
    }

    void closedMeshSeenFromOutsideLosesAboutHalf() {
        const Input in = fromAsset("sphere.ply");
        QVERIFY(in.watertight);
        const widgets::ClusteredMesh c = widgets::clusterTriangles(in.positions, in.indices, 64);
        for (const Eigen::Vector3d& dir :
             {Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(0.3, -0.5, 0.8).normalized()}) {
            const Eigen::Vector3d eye = in.centre + 3.0 * in.radius * dir;
            std::size_t skipped = 0, backFacing = 0;
            for (const auto& cl : c.clusters)
                if (widgets::clusterFacesAway(cl, eye.cast<float>())) skipped += cl.indexCount / 3;
            for (std::size_t i = 0; i < in.indices.size(); i += 3)
                backFacing += facing(in, &in.indices[i], eye) < 0.0;
            const double total = double(in.indices.size() / 3);
            // About half the triangles face away; the cones leave a band
            // near the silhouette, so at least 60 % of those go unsubmitted.
            QVERIFY2(double(backFacing) > 0.5 * total,
                     qPrintable(QString::number(backFacing / total)));
            QVERIFY2(double(skipped) > 0.6 * double(backFacing),
                     qPrintable(QString::number(skipped / double(backFacing))));
        }
    }

    void degenerateTrianglesAreNeverRejected() {
        const std::vector<Eigen::Vector3f> p = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {0, 0, 0}};
        const std::vector<std::uint32_t> idx = {0, 1, 2,
                                                0, 3, 1};  // collinear and repeated corners
        const widgets::ClusteredMesh c = widgets::clusterTriangles(p, idx);
        QCOMPARE(c.clusters.size(), std::size_t(1));
        QVERIFY(!c.clusters[0].cullable);
        QVERIFY(!widgets::clusterFacesAway(c.clusters[0], {0, -5, 0}));
    }
};

QTEST_APPLESS_MAIN(MeshClustersTest)
#include "tst_mesh_clusters.moc"
