// trigrasp-cli mesh, pick and collide: JSON on stdout, exit 2 with a message
// on stderr for unusable input.
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTemporaryDir>
#include <QtTest>

#include "../support/CliRun.h"
#include "TestMeshes.h"

namespace t = trigrasp::scene::test;

namespace {

using Run = trigrasp::test::CliRun;

Run cli(const QStringList& args) { return trigrasp::test::runCli(args, 60000); }

}  // namespace

class TestSceneCli : public QObject {
    Q_OBJECT
    QTemporaryDir dir_;
    QString box_;

private slots:
    void initTestCase() {
        box_ = QString::fromStdString(t::write(t::box({60, 50, 100}), t::Format::StlBinary,
                                               dir_.path().toStdString(), "box"));
    }

    void meshReportsSiNumbers() {
        const Run r = cli({"mesh", box_});
        QCOMPARE(r.code, 0);
        QCOMPARE(r.json["triangles"].toInt(), 12);
        QCOMPARE(r.json["vertices"].toInt(), 8);
        QCOMPARE(r.json["units"].toString(), QString("mm"));
        QCOMPARE(r.json["scale"].toDouble(), 0.001);
        QVERIFY(r.json["watertight"].toBool());
        QVERIFY(std::abs(r.json["volume"].toDouble() - 3e-4) < 1e-12);
        QVERIFY(std::abs(r.json["inertia_unit_density"].toArray()[2].toArray()[2].toDouble() -
                         3e-4 / 12 * (0.0036 + 0.0025)) < 1e-14);
        QCOMPARE(r.json["bounds"].toObject()["max"].toArray()[2].toDouble(), 0.05);
        QVERIFY(r.json["warnings"].toArray().isEmpty());
        QCOMPARE(cli({"mesh", box_, "--units", "cm"}).json["scale"].toDouble(), 0.01);
        // Inches, as the window offers them: the 100-unit side is 2.54 m.
        const Run inches = cli({"mesh", box_, "--units", "in"});
        QCOMPARE(inches.code, 0);
        QCOMPARE(inches.json["units"].toString(), QString("in"));
        QCOMPARE(inches.json["scale"].toDouble(), 0.0254);
        QCOMPARE(inches.json["bounds"].toObject()["max"].toArray()[2].toDouble(), 50 * 0.0254);
    }

    void pickHitsAndMisses() {
        const Run hit = cli({"pick", "--mesh", box_, "--origin", "0.1", "0", "0.01", "--direction",
                             "-1", "0", "0"});
        QCOMPARE(hit.code, 0);
        QVERIFY(hit.json["hit"].toBool());
        QVERIFY(std::abs(hit.json["position"].toArray()[0].toDouble() - 0.03) < 1e-9);
        QCOMPARE(hit.json["normal"].toArray()[0].toDouble(), -1.0);
        QVERIFY(std::abs(hit.json["distance"].toDouble() - 0.07) < 1e-9);
        const Run miss = cli(
            {"pick", "--mesh", box_, "--origin", "0.1", "1", "0", "--direction", "-1", "0", "0"});
        QCOMPARE(miss.code, 0);
        QCOMPARE(miss.json, QJsonObject({{"hit", false}}));
    }

    // --smooth keeps the can's rim as a crease (the wall near the bottom has a
    // horizontal normal; it leaned 9.2 degrees); --crease 100 smooths across it.
    void pickSmoothKeepsCreasesUnlessTold() {
        const QString can = QString(TRIGRASP_SOURCE_DIR) + "/assets/meshes/can.obj";
        const QStringList ray{"pick", "--mesh",      can,  "--origin", "0.3", "0.001",
                              "0.01", "--direction", "-1", "0",        "0"};
        const Run smooth = cli(ray + QStringList{"--smooth"});
        QCOMPARE(smooth.code, 0);
        QVERIFY(std::abs(smooth.json["normal"].toArray()[2].toDouble()) < 1e-9);
        const Run across = cli(ray + QStringList{"--smooth", "--crease", "100"});
        QCOMPARE(across.code, 0);
        QVERIFY(across.json["normal"].toArray()[2].toDouble() > 0.1);
        QCOMPARE(across.json["position"], smooth.json["position"]);
    }

    void collideDefaultSceneIsClear() {
        const Run r = cli({"collide", "--scene",
                           QString(TRIGRASP_SOURCE_DIR) + "/assets/scenes/default.trigrasp.json"});
        QCOMPARE(r.code, 0);
        QCOMPARE(r.json["colliding"].toBool(), false);
    }

    void meshWithoutVolumeHasNoCentreOfMass() {
        // One triangle: open, no volume. No centre of mass is printed beside
        // the warning that there is none, and "not closed" is said once.
        const QString tri = dir_.filePath("tri.obj");
        QFile f(tri);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write("v 0 0 0\nv 40 0 0\nv 0 40 0\nf 1 2 3\n");
        f.close();
        const Run r = cli({"mesh", tri});
        QCOMPARE(r.code, 0);
        QVERIFY(r.json.contains("center_of_mass"));
        QVERIFY(r.json["center_of_mass"].isNull());
        QVERIFY(r.json["inertia_unit_density"].isNull());
        QCOMPARE(r.json["warnings"].toArray(),
                 (QJsonArray{"the mesh is open (3 boundary edges): volume, centre of mass and "
                             "inertia are not those "
                             "of a solid",
                             "the mesh encloses no volume: no centre of mass or inertia"}));
        QVERIFY(r.json["center_of_mass"].isNull());
        QCOMPARE(cli({"mesh", box_}).json["center_of_mass"].toArray(),
                 (QJsonArray{0, 0, 0}));  // a solid keeps it
    }

    void collideWarnsAboutContacts() {
        // The box (mm) with contact 1 far off the surface and contact 3's
        // normal pointing out of it.
        const QJsonArray pose{0, 0, 1, 0};
        QJsonObject scene{
            {"format", "trigrasp.scene/1"},
            {"object", QJsonObject{{"mesh", "box.stl"},
                                   {"unit_scale", 0.001},
                                   {"pose", QJsonObject{{"position", QJsonArray{0, 0, 0.05}},
                                                        {"rotation_axis_angle", pose}}}}},
            {"contacts", QJsonArray{QJsonObject{{"position", QJsonArray{0.5, 0.5, 0.5}},
                                                {"normal", QJsonArray{-1, 0, 0}}},
                                    QJsonObject{{"position", QJsonArray{-0.03, 0, 0}},
                                                {"normal", QJsonArray{1, 0, 0}}},
                                    QJsonObject{{"position", QJsonArray{0, 0.025, 0}},
                                                {"normal", QJsonArray{0, 1, 0}}}}},
            {"friction", QJsonObject{{"mu0", 0.8}, {"safety_factor", 0.9}}}};
        const QString path = dir_.filePath("warn.trigrasp.json");
        QFile f(path);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write(QJsonDocument(scene).toJson());
        f.close();
        const Run r = cli({"collide", "--scene", path});
        QCOMPARE(r.code, 0);
        // 60 x 50 x 100 mm: 1 % of the 0.127 m diagonal; (0.5, 0.5, 0.5) is 0.81 m from the corner.
        QCOMPARE(r.json["warnings"].toArray(),
                 (QJsonArray{"finger 1 (contacts[0].position): expected a point on the surface "
                             "(within 0.0013 m, 1% of the "
                             "object's size), got one 0.81 m from it",
                             "finger 3 (contacts[2].normal): expected a normal pointing into the "
                             "object, got one pointing out of "
                             "it (180 degrees from the surface normal)"}));
        QCOMPARE(cli({"collide", "--scene",
                      QString(TRIGRASP_SOURCE_DIR) + "/assets/scenes/default.trigrasp.json"})
                     .json["warnings"]
                     .toArray(),
                 QJsonArray());
    }

    void collideNamesTheMeshField() {
        const QString path = dir_.filePath("gone.trigrasp.json");
        QFile f(path);
        QVERIFY(f.open(QIODevice::WriteOnly));
        QFile def(QString(TRIGRASP_SOURCE_DIR) + "/assets/scenes/default.trigrasp.json");
        QVERIFY(def.open(QIODevice::ReadOnly));
        QJsonObject root = QJsonDocument::fromJson(def.readAll()).object();
        QJsonObject o = root["object"].toObject();
        o["mesh"] = "gone.obj";
        root["object"] = o;
        f.write(QJsonDocument(root).toJson());
        f.close();
        const Run r = cli({"collide", "--scene", path});
        QCOMPARE(r.code, 2);
        QCOMPARE(r.err, "trigrasp-cli collide: object.mesh: cannot open mesh '" +
                            dir_.filePath("gone.obj") + "': no such file\n");
    }

    void unusableInputExitsTwo_data() {
        QTest::addColumn<QStringList>("args");
        QTest::newRow("mesh missing") << QStringList{"mesh", "/nonexistent.stl"};
        QTest::newRow("mesh no file") << QStringList{"mesh"};
        QTest::newRow("mesh bad units") << QStringList{"mesh", "x.stl", "--units", "inch"};
        QTest::newRow("pick no direction")
            << QStringList{"pick", "--mesh", "x.stl", "--origin", "0", "0", "0"};
        QTest::newRow("pick bad number") << QStringList{
            "pick", "--mesh", "x.stl", "--origin", "0", "a", "0", "--direction", "1", "0", "0"};
        QTest::newRow("pick crease too wide") << QStringList{
            "pick",        "--mesh", "x.stl", "--origin", "0",        "0",        "0",
            "--direction", "1",      "0",     "0",        "--smooth", "--crease", "200"};
        QTest::newRow("pick crease not a number") << QStringList{
            "pick",        "--mesh", "x.stl", "--origin", "0",        "0",        "0",
            "--direction", "1",      "0",     "0",        "--smooth", "--crease", "wide"};
        QTest::newRow("pick crease without smooth")
            << QStringList{"pick",        "--mesh", "x.stl", "--origin", "0",        "0", "0",
                           "--direction", "1",      "0",     "0",        "--crease", "40"};
        QTest::newRow("pick zero direction") << QStringList{
            "pick", "--mesh", "x.stl", "--origin", "0", "0", "0", "--direction", "0", "0", "0"};
        QTest::newRow("collide no scene") << QStringList{"collide"};
        QTest::newRow("collide missing") << QStringList{"collide", "--scene", "/nonexistent.json"};
    }
    void unusableInputExitsTwo() {
        QFETCH(QStringList, args);
        const Run r = cli(args);
        QCOMPARE(r.code, 2);
        QVERIFY(!r.err.isEmpty());
        QVERIFY(r.json.isEmpty());
    }
};

QTEST_GUILESS_MAIN(TestSceneCli)
#include "tst_scene_cli.moc"
