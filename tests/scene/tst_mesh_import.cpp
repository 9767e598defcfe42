// The same object in every format gives the same numbers; units are guessed
// from the size; merged meshes, winding repair, progress and cancel.
#include <QTemporaryDir>
#include <QtTest>

#include "TestMeshes.h"
#include "scene/MassProperties.h"
#include "scene/MeshLoader.h"

using namespace trigrasp::scene;
namespace t = trigrasp::scene::test;

class TestMeshImport : public QObject {
    Q_OBJECT
    QTemporaryDir dir_;
    std::string dir() const { return dir_.path().toStdString(); }

private slots:
    void everyFormatSameNumbers_data() {
        QTest::addColumn<int>("format");
        for (auto f : t::allFormats())
            QTest::newRow(t::formatName(f).c_str()) << static_cast<int>(f);
    }
    void everyFormatSameNumbers() {
        QFETCH(int, format);
        // A millimetre cylinder off the origin: 64 sides, 256 triangles.
        t::Soup s = t::cylinder(35.0, 120.0, 64);
        for (auto& v : s.v) v += Eigen::Vector3d(10, -5, 0);
        const auto f = static_cast<t::Format>(format);
        const std::string path = t::write(s, f, dir(), "can_" + t::formatName(f));
        const MeshLoadResult r = loadMesh(path, Units::Auto);
        QCOMPARE(r.units, Units::Millimetre);
        QVERIFY(r.unitsGuessed);
        QCOMPARE(r.scale, 0.001);
        QCOMPARE(r.mesh->triangles.size(), s.t.size());
        QCOMPARE(r.mesh->vertices.size(), s.v.size());
        QVERIFY2(r.mesh->watertight, path.c_str());
        QVERIFY2(r.warnings.empty(),
                 r.warnings.empty() ? "" : r.warnings.front().english().c_str());
        const MassProperties p = computeMassProperties(*r.mesh);
        const double prism = 0.5 * 64 * 0.035 * 0.035 * std::sin(2 * M_PI / 64) * 0.12;
        // Files store float32 (relative 6e-8) or 9 digits: volume (cubic) and
        // inertia (quintic) agree to 5 * 6e-8 = 3e-7, rounded up to 1e-6.
        QVERIFY2(std::abs(p.volume / prism - 1) < 1e-6, QByteArray::number(p.volume / prism - 1));
        QVERIFY((p.centerOfMass - Eigen::Vector3d(0.010, -0.005, 0.060)).norm() < 1e-8);
        const double izz = 0.5 * prism * 0.035 * 0.035;
        QVERIFY(std::abs(p.inertiaUnitDensity(2, 2) / izz - 1) <
                0.003);  // prism vs circle, 1 - cos^2(pi/64)
    }

    void unitsGuessedFromSize_data() {
        QTest::addColumn<double>("size");
        QTest::addColumn<int>("units");
        QTest::newRow("120 mm can") << 120.0 << int(Units::Millimetre);
        QTest::newRow("6 units") << 6.0 << int(Units::Millimetre);
        QTest::newRow("2.5 cm") << 2.5 << int(Units::Centimetre);
        QTest::newRow("0.3 m") << 0.3 << int(Units::Metre);
        QTest::newRow("0.01 m") << 0.01 << int(Units::Metre);
    }
    void unitsGuessedFromSize() {
        QFETCH(double, size);
        QFETCH(int, units);
        const std::string path = t::write(t::box({size, size / 2, size / 3}), t::Format::StlBinary,
                                          dir(), "box" + std::to_string(size));
        const auto r = loadMesh(path, Units::Auto);
        QCOMPARE(int(r.units), units);
        QVERIFY(std::abs(r.fileExtent - size) < 1e-6 * size);  // stored as float32
        QVERIFY(std::abs(r.mesh->diagonal() -
                         r.scale * Eigen::Vector3d(size, size / 2, size / 3).norm()) < 1e-6 * size);
        const auto asCm = loadMesh(path, Units::Centimetre);
        QCOMPARE(asCm.units, Units::Centimetre);
        QVERIFY(!asCm.unitsGuessed);
        QVERIFY(std::abs(asCm.mesh->boundsMax.x() - 0.005 * size) < 1e-6 * size);
        const auto custom = loadMesh(path, 0.0254);
        QCOMPARE(custom.scale, 0.0254);
    }

    void invertedWindingIsRepaired() {
        t::Soup s = t::box({60, 50, 100});
        for (auto& tri : s.t) std::swap(tri[1], tri[2]);
        const auto r = loadMesh(t::write(s, t::Format::Obj, dir(), "inverted"), Units::Millimetre);
        QCOMPARE(r.report.flippedTriangles, std::size_t(12));
        QVERIFY(computeMassProperties(*r.mesh).volume > 0);
    }

    void cavityKeepsItsInwardWinding_data() {
        QTest::addColumn<bool>("cavityWoundOutward");
        QTest::addColumn<int>("flipped");
        QTest::newRow("cavity wound into the cavity (correct)") << false << 0;
        QTest::newRow("cavity wound like a solid (repaired)") << true << 12;
    }
    void cavityKeepsItsInwardWinding() {
        // 40 x 30 x 20 mm with a 20 x 10 x 10 mm cavity: 24000 - 2000 mm^3.
        QFETCH(bool, cavityWoundOutward);
        QFETCH(int, flipped);
        t::Soup s = t::box({40, 30, 20});
        t::Soup cavity = t::box({20, 10, 10});
        const auto base = static_cast<std::uint32_t>(s.v.size());
        s.v.insert(s.v.end(), cavity.v.begin(), cavity.v.end());
        for (auto tri : cavity.t) {
            if (!cavityWoundOutward) std::swap(tri[1], tri[2]);
            s.t.push_back({tri[0] + base, tri[1] + base, tri[2] + base});
        }
        const auto r = loadMesh(t::write(s, t::Format::Obj, dir(), "hollow"), Units::Millimetre);
        QVERIFY(r.mesh->watertight);
        const MassProperties p = computeMassProperties(*r.mesh);
        // Integer millimetres scaled by 0.001: the volume is exact to rounding (1e-15 relative).
        QVERIFY2(std::abs(p.volume / 2.2e-5 - 1) < 1e-12, QByteArray::number(p.volume, 'g', 17));
        QCOMPARE(r.report.components, std::size_t(2));
        QCOMPARE(r.report.cavities, std::size_t(1));
        QCOMPARE(r.report.flippedTriangles, std::size_t(flipped));
        QVERIFY(p.centerOfMass.norm() < 1e-15);  // both boxes centred on the origin
        // Inertia about z: the outer box's minus the cavity's, (a^2 + b^2) V / 12.
        const double izz =
            (0.04 * 0.04 + 0.03 * 0.03) * 2.4e-5 / 12 - (0.02 * 0.02 + 0.01 * 0.01) * 2e-6 / 12;
        QVERIFY2(std::abs(p.inertiaUnitDensity(2, 2) / izz - 1) < 1e-12,
                 QByteArray::number(p.inertiaUnitDensity(2, 2)));
    }

    void nestedShellsAlternate() {
        // A 10 mm cube floating in the cavity of a 40 mm cube with 30 mm
        // cavity: depth 0 and 2 are solid, depth 1 a cavity, whatever the
        // file's winding (here all three wound like solids).
        t::Soup s;
        for (double side : {40.0, 30.0, 10.0}) {
            const t::Soup b = t::box({side, side, side});
            const auto base = static_cast<std::uint32_t>(s.v.size());
            s.v.insert(s.v.end(), b.v.begin(), b.v.end());
            for (const auto& tri : b.t)
                s.t.push_back({tri[0] + base, tri[1] + base, tri[2] + base});
        }
        const auto r = loadMesh(t::write(s, t::Format::Obj, dir(), "nested"), Units::Millimetre);
        const double v = computeMassProperties(*r.mesh).volume;
        QVERIFY2(std::abs(v / (64e-6 - 27e-6 + 1e-6) - 1) < 1e-12, QByteArray::number(v, 'g', 17));
        QCOMPARE(r.report.cavities, std::size_t(1));
        QCOMPARE(r.report.flippedTriangles, std::size_t(12));
    }

    void separateInvertedPartsAreEachTurnedOutward() {
        // Two cubes side by side, the second wound inward: neither is inside
        // the other, so both are solids (not one minus the other).
        t::Soup s = t::box({10, 10, 10});
        const t::Soup b = t::box({10, 10, 10});
        const auto base = static_cast<std::uint32_t>(s.v.size());
        for (const auto& v : b.v) s.v.push_back(v + Eigen::Vector3d(30, 0, 0));
        for (const auto& tri : b.t) s.t.push_back({tri[0] + base, tri[2] + base, tri[1] + base});
        const auto r = loadMesh(t::write(s, t::Format::Obj, dir(), "apart"), Units::Millimetre);
        QCOMPARE(r.report.cavities, std::size_t(0));
        QCOMPARE(r.report.flippedTriangles, std::size_t(12));
        QVERIFY(std::abs(computeMassProperties(*r.mesh).volume / 2e-6 - 1) < 1e-12);
    }

    void mixedWindingIsMadeConsistent() {
        t::Soup s = t::uvSphere(40, 24, 12);
        for (std::size_t i = 0; i < s.t.size(); i += 3) std::swap(s.t[i][1], s.t[i][2]);
        const auto r =
            loadMesh(t::write(s, t::Format::PlyBinary, dir(), "mixed"), Units::Millimetre);
        QVERIFY(r.mesh->watertight);
        QVERIFY(r.report.flippedTriangles > 0);
        QVERIFY(
            std::abs(computeMassProperties(*r.mesh).volume -
                     computeMassProperties(*loadMesh(t::write(t::uvSphere(40, 24, 12),
                                                              t::Format::PlyBinary, dir(), "clean"),
                                                     Units::Millimetre)
                                                .mesh)
                         .volume) < 1e-12);
    }

    void severalMeshesMerge() {
        // Two boxes as two OBJ groups: one mesh with both, two closed parts.
        t::Soup a = t::box({10, 10, 10}), b = t::box({10, 10, 10});
        std::string obj = "o first\n";
        for (const auto& v : a.v)
            obj += "v " + std::to_string(v.x()) + " " + std::to_string(v.y()) + " " +
                   std::to_string(v.z()) + "\n";
        for (const auto& v : b.v)
            obj += "v " + std::to_string(v.x() + 30) + " " + std::to_string(v.y()) + " " +
                   std::to_string(v.z()) + "\n";
        for (const auto& f : a.t)
            obj += "f " + std::to_string(f[0] + 1) + " " + std::to_string(f[1] + 1) + " " +
                   std::to_string(f[2] + 1) + "\n";
        obj += "o second\n";
        for (const auto& f : b.t)
            obj += "f " + std::to_string(f[0] + 9) + " " + std::to_string(f[1] + 9) + " " +
                   std::to_string(f[2] + 9) + "\n";
        t::writeBytes(dir() + "/two.obj", obj);
        const auto r = loadMesh(dir() + "/two.obj", Units::Millimetre);
        QCOMPARE(r.mesh->triangles.size(), std::size_t(24));
        QCOMPARE(r.report.components, std::size_t(2));
        QVERIFY(r.mesh->watertight);
        QVERIFY(std::abs(computeMassProperties(*r.mesh).volume - 2e-6) < 1e-15);
    }

    void progressAndCancel() {
        const std::string path =
            t::write(t::uvSphere(40, 96, 48), t::Format::StlBinary, dir(), "progress");
        MeshLoader loader;
        std::vector<double> seen;
        loader.setProgressCallback([&](double f) { seen.push_back(f); });
        loader.load(path);
        QVERIFY(!seen.empty());
        QCOMPARE(seen.back(), 1.0);
        for (double f : seen) QVERIFY(f >= 0 && f <= 1);

        MeshLoader cancelling;
        cancelling.setProgressCallback([&](double) { cancelling.cancel(); });
        QVERIFY_THROWS_EXCEPTION(MeshLoadCancelled, cancelling.load(path));
        MeshLoader before;
        before.cancel();
        QVERIFY_THROWS_EXCEPTION(MeshLoadCancelled, before.load(path));
    }

    void collectorWeldMatchesCleanupWeld() {
        // The same soup welded by PositionWelder up front (RawMesh::welded) or by cleanupMesh.
        const auto box = t::box({0.02, 0.03, 0.04});
        RawMesh corners;
        for (const auto& tri : box.t) {
            const auto base = static_cast<std::uint32_t>(corners.positions.size());
            for (auto i : tri) corners.positions.push_back(box.v[i]);
            corners.triangles.push_back({base, base + 1, base + 2});
        }
        corners.positions.push_back(
            {NAN, 0, 0});  // a non-finite corner drops its triangle either way
        corners.triangles.push_back(
            {0, 1, static_cast<std::uint32_t>(corners.positions.size() - 1)});
        RawMesh welded;
        welded.welded = true;
        {
            PositionWelder w(welded.positions, corners.positions.size());
            std::vector<std::uint32_t> map;
            for (const auto& p : corners.positions) map.push_back(w.add(p));
            for (const auto& tri : corners.triangles)
                welded.triangles.push_back({map[tri[0]], map[tri[1]], map[tri[2]]});
        }
        QCOMPARE(welded.positions.size(), std::size_t(9));  // 8 corners and the NaN kept apart
        CleanupReport ra, rb;
        const TriangleMesh a = cleanupMesh(corners, ra), b = cleanupMesh(welded, rb);
        QCOMPARE(a.vertices, b.vertices);
        QCOMPARE(a.triangles, b.triangles);
        QCOMPARE(ra.nonFiniteTriangles, std::size_t(1));
        QCOMPARE(rb.nonFiniteTriangles, std::size_t(1));
        QVERIFY(a.watertight && b.watertight);
    }

    void assetsLoadClosed_data() {
        QTest::addColumn<QString>("file");
        QTest::addColumn<int>("units");
        for (const char* f : {"can.obj", "box.stl", "sphere.ply", "torus.stl", "bracket.off"})
            QTest::newRow(f) << f << int(Units::Millimetre);
        for (const char* f : {"mug.gltf", "screwdriver.glb"})
            QTest::newRow(f) << f << int(Units::Metre);
    }
    void assetsLoadClosed() {
        QFETCH(QString, file);
        QFETCH(int, units);
        const auto r = loadMesh(
            std::string(TRIGRASP_SOURCE_DIR) + "/assets/meshes/" + file.toStdString(), Units::Auto);
        QCOMPARE(int(r.units), units);
        QVERIFY(r.mesh->watertight);
        QVERIFY(r.warnings.empty());
        QVERIFY(std::abs(r.mesh->boundsMin.z()) < 1e-6);  // rests on the table
    }
};

QTEST_GUILESS_MAIN(TestMeshImport)
#include "tst_mesh_import.moc"
