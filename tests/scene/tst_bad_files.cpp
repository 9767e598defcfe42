// Bad files never crash and never load silently wrong: unusable files throw
// MeshLoadError saying why, files with a few bad triangles load with a
// warning that counts them.
#include <QTemporaryDir>
#include <QtTest>
#include <fstream>
#include <random>

#include "TestMeshes.h"
#include "scene/MeshLoader.h"

using namespace trigrasp::scene;
namespace t = trigrasp::scene::test;

namespace {

std::string boxObj(const std::string& extraVertices, const std::string& extraFaces) {
    const t::Soup s = t::box({60, 50, 100});
    std::string obj;
    for (const auto& v : s.v)
        obj += "v " + std::to_string(v.x()) + " " + std::to_string(v.y()) + " " +
               std::to_string(v.z()) + "\n";
    obj += extraVertices;
    for (const auto& f : s.t)
        obj += "f " + std::to_string(f[0] + 1) + " " + std::to_string(f[1] + 1) + " " +
               std::to_string(f[2] + 1) + "\n";
    return obj + extraFaces;
}

}  // namespace

class TestBadFiles : public QObject {
    Q_OBJECT
    QTemporaryDir dir_;
    std::string path(const std::string& name) const {
        return dir_.path().toStdString() + "/" + name;
    }

    QString errorOf(const std::string& file) {
        try {
            loadMesh(file, Units::Auto);
        } catch (const MeshLoadError& e) {
            return QString::fromStdString(e.what());
        }
        return {};
    }

private slots:
    void unusableFilesSayWhy_data() {
        QTest::addColumn<QString>("name");
        QTest::addColumn<QByteArray>("bytes");
        QTest::addColumn<QString>("expected");
        std::string stl;
        {
            const std::string p = t::write(t::box({60, 50, 100}), t::Format::StlBinary,
                                           dir_.path().toStdString(), "whole");
            std::ifstream f(p, std::ios::binary);
            stl.assign(std::istreambuf_iterator<char>(f), {});
        }
        std::mt19937 rng(7);
        QByteArray garbage(4096, '\0');
        for (auto& c : garbage) c = static_cast<char>(rng());
        QTest::newRow("empty") << "empty.stl" << QByteArray() << "empty";
        QTest::newRow("truncated binary stl")
            << "truncated.stl" << QByteArray::fromStdString(stl.substr(0, 300)) << "cannot read";
        QTest::newRow("garbage stl") << "garbage.stl" << garbage << "cannot";
        QTest::newRow("garbage ply") << "garbage.ply" << garbage << "cannot read";
        QTest::newRow("garbage glb") << "garbage.glb" << garbage << "cannot read";
        QTest::newRow("garbage 3mf") << "garbage.3mf" << garbage << "cannot read";
        QTest::newRow("binary stl named obj")
            << "wrong.obj" << QByteArray::fromStdString(stl) << "cannot";
        QTest::newRow("unknown extension")
            << "mesh.xyz123" << QByteArray("v 0 0 0\n") << "expected a mesh file extension";
        QTest::newRow("no extension") << "mesh" << QByteArray("v 0 0 0\n") << "no extension";
        QTest::newRow("vertices only")
            << "points.obj" << QByteArray("v 0 0 0\nv 1 0 0\nv 0 1 0\n") << "cannot";
        QTest::newRow("all degenerate")
            << "flat.obj" << QByteArray("v 0 0 0\nv 1 0 0\nv 2 0 0\nf 1 2 3\nf 1 1 2\n")
            << "usable triangle";
        QTest::newRow("all nan") << "nan.obj"
                                 << QByteArray("v nan 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n") << "";
        QTest::newRow("broken gltf json")
            << "broken.gltf" << QByteArray("{\"asset\": {\"version\": \"2.0\"}, \"meshes\": [")
            << "cannot read";
        QTest::newRow("gltf missing buffer")
            << "nobuf.gltf"
            << QByteArray(
                   R"({"asset":{"version":"2.0"},"buffers":[{"byteLength":48,"uri":"missing.bin"}]})")
            << "cannot";
    }
    void unusableFilesSayWhy() {
        QFETCH(QString, name);
        QFETCH(QByteArray, bytes);
        QFETCH(QString, expected);
        t::writeBytes(path(name.toStdString()), bytes.toStdString());
        const QString error = errorOf(path(name.toStdString()));
        qInfo("%s: %s", qPrintable(name), qPrintable(error));
        QVERIFY2(!error.isEmpty(), "expected a MeshLoadError");
        QVERIFY2(error.contains(expected), qPrintable(error));
    }

    void missingFile() { QVERIFY(errorOf(path("nowhere.obj")).contains("no such file")); }
    void directory() { QVERIFY(errorOf(dir_.path().toStdString()).contains("cannot")); }

    void fewBadTrianglesLoadWithWarning_data() {
        QTest::addColumn<QByteArray>("obj");
        QTest::addColumn<QString>("warning");
        QTest::addColumn<int>("triangles");
        QTest::newRow("nan vertex") << QByteArray::fromStdString(boxObj("v nan 0 0\n", "f 9 1 2\n"))
                                    << "1 of 13 triangles with a NaN" << 12;
        QTest::newRow("inf vertex")
            << QByteArray::fromStdString(boxObj("v inf 0 0\n", "f 9 1 2\nf 9 2 3\n")) << "2 of 14"
            << 12;
        QTest::newRow("repeated corner")
            << QByteArray::fromStdString(boxObj("", "f 1 1 2\n")) << "1 of 13 degenerate" << 12;
        QTest::newRow("collinear corners")
            << QByteArray::fromStdString(boxObj("v 0 -25 -50\n", "f 1 9 2\n")) << "degenerate"
            << 12;
        QTest::newRow("non-manifold fin")
            << QByteArray::fromStdString(boxObj("v 0 0 200\n", "f 1 2 9\n")) << "non-manifold"
            << 13;
        QTest::newRow("hole") << QByteArray::fromStdString(
                                     boxObj("", "").substr(0, boxObj("", "").rfind("f ")))
                              << "open" << 11;
    }
    void fewBadTrianglesLoadWithWarning() {
        QFETCH(QByteArray, obj);
        QFETCH(QString, warning);
        QFETCH(int, triangles);
        const std::string p = path("warn.obj");
        t::writeBytes(p, obj.toStdString());
        const auto r = loadMesh(p, Units::Auto);
        QCOMPARE(int(r.mesh->triangles.size()), triangles);
        QString all;
        for (const auto& w : r.warnings) all += QString::fromStdString(w.english()) + "\n";
        qInfo("%s", qPrintable(all));
        QVERIFY2(all.contains(warning), qPrintable(all));
        for (const auto& v : r.mesh->vertices) QVERIFY(v.allFinite());
    }

    void randomCorruptionNeverCrashes() {
        std::string stl;
        {
            const std::string p = t::write(t::uvSphere(40, 16, 8), t::Format::StlBinary,
                                           dir_.path().toStdString(), "src");
            std::ifstream f(p, std::ios::binary);
            stl.assign(std::istreambuf_iterator<char>(f), {});
        }
        std::mt19937 rng(11);
        for (int round = 0; round < 40; ++round) {
            std::string bad = stl;
            for (int k = 0; k < 20; ++k)
                bad[84 + rng() % (bad.size() - 84)] = static_cast<char>(rng());
            t::writeBytes(path("corrupt.stl"), bad);
            try {
                const auto r = loadMesh(path("corrupt.stl"), Units::Auto);
                for (const auto& v : r.mesh->vertices) QVERIFY(v.allFinite());
            } catch (const MeshLoadError&) {
            }
        }
    }
};

QTEST_GUILESS_MAIN(TestBadFiles)
#include "tst_bad_files.moc"
