// The drag-time copy of a large mesh (scene/Decimate.h): about the asked
// number of triangles, every vertex near the surface, flat faces and edges
// where they were, the winding (and so the volume) kept.
#include <QtTest>
#include <cmath>

#include "TestMeshes.h"
#include "scene/Decimate.h"
#include "scene/MassProperties.h"
#include "scene/MeshCleanup.h"

using namespace trigrasp::scene;
namespace t = trigrasp::scene::test;

namespace {

MeshPtr meshOf(const t::Soup& s) {
    CleanupReport r;
    return std::make_shared<TriangleMesh>(cleanupMesh(RawMesh{s.v, s.t}, r));
}

/// An axis-aligned box from -H to H with each face an N x N grid of quads.
t::Soup finelyDividedBox(const Eigen::Vector3d& h, int n) {
    t::Soup s;
    for (int axis = 0; axis < 3; ++axis)
        for (int side : {-1, 1}) {
            const int u = (axis + 1) % 3, v = (axis + 2) % 3;
            const auto base = static_cast<std::uint32_t>(s.v.size());
            for (int i = 0; i <= n; ++i)
                for (int j = 0; j <= n; ++j) {
                    Eigen::Vector3d p;
                    p[axis] = side * h[axis];
                    p[u] = h[u] * (2.0 * i / n - 1);
                    p[v] = h[v] * (2.0 * j / n - 1);
                    s.v.push_back(p);
                }
            const auto at = [&](int i, int j) {
                return base + static_cast<std::uint32_t>(i * (n + 1) + j);
            };
            for (int i = 0; i < n; ++i)
                for (int j = 0; j < n; ++j) {
                    // u x v points along +axis: counter-clockwise seen from outside on the + side.
                    if (side > 0) {
                        s.t.push_back({at(i, j), at(i + 1, j), at(i + 1, j + 1)});
                        s.t.push_back({at(i, j), at(i + 1, j + 1), at(i, j + 1)});
                    } else {
                        s.t.push_back({at(i, j), at(i + 1, j + 1), at(i + 1, j)});
                        s.t.push_back({at(i, j), at(i, j + 1), at(i + 1, j + 1)});
                    }
                }
        }
    return s;
}

}  // namespace

class TestDecimate : public QObject {
    Q_OBJECT
private slots:
    void sphereKeepsItsShape() {
        const double radius = 0.04;
        const MeshPtr fine = meshOf(t::uvSphere(radius, 200, 100));
        QVERIFY(fine->triangles.size() > 39000);
        const std::size_t target = 4000;
        const Decimated d = decimate(fine, target);
        QVERIFY(d.mesh != fine);
        QVERIFY2(
            d.mesh->triangles.size() <= target * 5 / 4 && d.mesh->triangles.size() >= target / 2,
            QByteArray::number(qulonglong(d.mesh->triangles.size())));
        QVERIFY(d.cellSize > 0);
        double worst = 0;
        for (const Eigen::Vector3d& v : d.mesh->vertices)
            worst = std::max(worst, std::abs(v.norm() - radius));
        // Within one cell diagonal, as documented; the quadric placement does far better.
        QVERIFY2(worst <= std::sqrt(3.0) * d.cellSize, QByteArray::number(worst / d.cellSize));
        QVERIFY2(worst <= 0.1 * d.cellSize, QByteArray::number(worst / d.cellSize));
        // Outward winding kept: the volume is the sphere's to a few percent
        // (the chords of a mesh of this size lose 1 - cos^2 of half a facet).
        const double before = computeMassProperties(*fine).volume,
                     after = computeMassProperties(*d.mesh).volume;
        QVERIFY2(std::abs(after / before - 1) < 0.02, QByteArray::number(after / before));
        QVERIFY(d.mesh->watertight == fine->watertight);
    }

    void boxKeepsFacesAndEdges() {
        const Eigen::Vector3d h(0.03, 0.025, 0.05);
        const MeshPtr fine = meshOf(finelyDividedBox(h, 60));
        QCOMPARE(fine->triangles.size(), std::size_t(6 * 60 * 60 * 2));
        const Decimated d = decimate(fine, 2000);
        QVERIFY(d.mesh != fine);
        QVERIFY(d.mesh->triangles.size() <= 2500);
        // Every vertex on the box's surface: as far inside as it is from the nearest face.
        for (const Eigen::Vector3d& v : d.mesh->vertices) {
            const double outside = (v.cwiseAbs() - h).maxCoeff();
            QVERIFY2(std::abs(outside) < 1e-3 * d.cellSize,
                     QByteArray::number(outside / d.cellSize));
        }
        // The eight corners are still there.
        for (int c = 0; c < 8; ++c) {
            const Eigen::Vector3d corner((c & 1 ? 1 : -1) * h.x(), (c & 2 ? 1 : -1) * h.y(),
                                         (c & 4 ? 1 : -1) * h.z());
            double nearest = 1;
            for (const Eigen::Vector3d& v : d.mesh->vertices)
                nearest = std::min(nearest, (v - corner).norm());
            QVERIFY2(nearest < 1e-3 * d.cellSize, QByteArray::number(nearest / d.cellSize));
        }
        const double after = computeMassProperties(*d.mesh).volume;
        QVERIFY2(std::abs(after / (8 * h.prod()) - 1) < 1e-3,
                 QByteArray::number(after / (8 * h.prod())));
    }

    void smallMeshIsItself() {
        const MeshPtr box = meshOf(t::box({0.06, 0.05, 0.1}));
        const Decimated d = decimate(box, 20000);
        QCOMPARE(d.mesh.get(), box.get());
        QCOMPARE(d.cellSize, 0.0);
    }
};

QTEST_APPLESS_MAIN(TestDecimate)
#include "tst_decimate.moc"
