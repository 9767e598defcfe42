// Crease-aware smooth normals (scene/SmoothNormals.h) on every bundled mesh,
// near the rims and edges of each triangle: a flat face gives its face normal,
// a vertical wall a horizontal normal, and no normal leans across a crease.
// Before, the vertex normals averaged the wall with the bottom: `pick
// --smooth` gave 11.4 degrees off horizontal on the mug's wall at z = 0.02
// and 9.2 on the can's at z = 0.01.
#include <Eigen/Geometry>
#include <QtTest>
#include <cmath>
#include <numbers>
#include <set>

#include "scene/MeshLoader.h"
#include "scene/RayPicker.h"
#include "scene/SmoothNormals.h"

using namespace trigrasp::scene;

namespace {

MeshPtr asset(const QString& file) {
    return loadMesh(std::string(TRIGRASP_SOURCE_DIR) + "/assets/meshes/" + file.toStdString(),
                    Units::Auto)
        .mesh;
}

double degreesBetween(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
    return std::atan2(a.cross(b).norm(), a.dot(b)) * 180.0 / std::numbers::pi;
}

/// Barycentrics (u, v) near every corner and edge of a triangle, and its centre.
const std::vector<std::pair<double, double>> kNearEdges = {
    {1e-4, 1e-4}, {1 - 2e-4, 1e-4}, {1e-4, 1 - 2e-4},
    {0.5, 1e-4},  {1e-4, 0.5},      {0.5 - 1e-4, 0.5 - 1e-4},
    {0.25, 1e-4}, {1e-4, 0.75},     {1.0 / 3, 1.0 / 3}};

}  // namespace

class TestSmoothNormals : public QObject {
    Q_OBJECT
private slots:
    void bundledMeshes_data() {
        QTest::addColumn<QString>("file");
        QTest::addColumn<bool>("allFlat");   // every face of the mesh lies in a flat region
        QTest::addColumn<bool>("someFlat");  // caps, ends or sides
        for (const char* f : {"sphere.ply", "torus.stl"}) QTest::newRow(f) << f << false << false;
        for (const char* f : {"can.obj", "mug.gltf", "screwdriver.glb"})
            QTest::newRow(f) << f << false << true;
        for (const char* f : {"box.stl", "bracket.off"}) QTest::newRow(f) << f << true << true;
    }
    void bundledMeshes() {
        QFETCH(QString, file);
        QFETCH(bool, allFlat);
        QFETCH(bool, someFlat);
        const MeshPtr mesh = asset(file);
        const SmoothNormals normals(mesh);
        const double creaseCos = std::cos(kDefaultCreaseDeg * std::numbers::pi / 180.0);
        // The triangles around each vertex, by brute force from the triangle list.
        std::vector<std::vector<std::uint32_t>> around(mesh->vertices.size());
        for (std::uint32_t t = 0; t < mesh->triangles.size(); ++t)
            for (auto vi : mesh->triangles[t]) around[vi].push_back(t);
        int flatFaces = 0, walls = 0;
        for (std::uint32_t t = 0; t < mesh->triangles.size(); ++t) {
            const Eigen::Vector3d face = mesh->faceNormal(t);
            // The triangles that touch T and meet it at less than the crease angle.
            std::set<std::uint32_t> smoothWith;
            for (auto vi : mesh->triangles[t])
                for (auto f : around[vi])
                    if (mesh->faceNormal(f).dot(face) >= creaseCos) smoothWith.insert(f);
            bool flat = true, wall = true;
            double widest = 0;
            for (auto f : smoothWith) {
                const Eigen::Vector3d n = mesh->faceNormal(f);
                flat = flat && degreesBetween(n, face) < 1e-6;
                wall = wall && n.z() == 0.0;
                widest = std::max(widest, degreesBetween(n, face));
            }
            flatFaces += flat;
            walls += wall && !flat;
            for (const auto& [u, v] : kNearEdges) {
                const Eigen::Vector3d n = normals.at(t, u, v);
                QVERIFY(std::abs(n.norm() - 1) < 1e-12);
                const QString where = QString("%1 triangle %2 at (%3, %4): (%5, %6, %7)")
                                          .arg(file)
                                          .arg(t)
                                          .arg(u)
                                          .arg(v)
                                          .arg(n.x(), 0, 'g', 17)
                                          .arg(n.y(), 0, 'g', 17)
                                          .arg(n.z(), 0, 'g', 17);
                if (flat) QVERIFY2((n - face).norm() < 1e-9, qPrintable(where));
                // A vertical wall between other vertical walls stays horizontal.
                if (wall) QVERIFY2(std::abs(n.z()) < 1e-9, qPrintable(where));
                // Never further from the face than the widest smooth neighbour.
                QVERIFY2(degreesBetween(n, face) <= widest + 1e-9, qPrintable(where));
            }
        }
        if (allFlat) QCOMPARE(flatFaces, int(mesh->triangles.size()));
        QCOMPARE(flatFaces > 0, someFlat);
        if (file == "can.obj" || file == "mug.gltf") QVERIFY(walls > 0);
    }

    // The two picks of the report, through RayPicker as `pick --smooth` does.
    void verticalWallsNearTheBottomAreHorizontal_data() {
        QTest::addColumn<QString>("file");
        QTest::addColumn<double>("z");
        QTest::newRow("mug at z = 0.02") << "mug.gltf" << 0.02;
        QTest::newRow("can at z = 0.01") << "can.obj" << 0.01;
        QTest::newRow("can at z = 0.119") << "can.obj" << 0.119;
    }
    void verticalWallsNearTheBottomAreHorizontal() {
        QFETCH(QString, file);
        QFETCH(double, z);
        const RayPicker picker(std::make_shared<BulletMesh>(asset(file)));
        for (double deg : {180.0, 200.0, 250.0, 300.0}) {  // the mug's handle is at 0 degrees
            const double a = deg * std::numbers::pi / 180.0;
            const Eigen::Vector3d radial(std::cos(a), std::sin(a), 0.0);
            const auto hit =
                picker.pick(0.3 * radial + Eigen::Vector3d(0, 0, z), -radial, NormalMode::Smooth);
            QVERIFY(hit);
            QVERIFY2(std::abs(hit->normalInward.z()) < 1e-9,
                     QByteArray::number(hit->normalInward.z(), 'g', 17));
            QVERIFY(hit->normalInward.dot(radial) < -0.99);
        }
    }

    // A crease angle above the wall-to-bottom angle smooths across the rim
    // again: the setting is what decides.
    void creaseAngleIsASetting() {
        const RayPicker picker(std::make_shared<BulletMesh>(asset("can.obj")));
        const Eigen::Vector3d from(0.3, 0.001, 0.01), dir(-1, 0, 0);
        const auto sharp = picker.pick(from, dir, NormalMode::Smooth, kDefaultCreaseDeg);
        const auto blended = picker.pick(from, dir, NormalMode::Smooth, 100.0);
        QVERIFY(sharp && blended);
        QVERIFY(std::abs(sharp->normalInward.z()) < 1e-9);
        // blended with the bottom's: the inward normal leans up into the can
        QVERIFY2(blended->normalInward.z() > 0.01, QByteArray::number(blended->normalInward.z()));
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument,
                                 picker.pick(from, dir, NormalMode::Smooth, 181.0));
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument,
                                 picker.pick(from, dir, NormalMode::Smooth, std::nan("")));
    }
};

QTEST_GUILESS_MAIN(TestSmoothNormals)
#include "tst_smooth_normals.moc"
