// The scene document: round trip, atomic save, validation errors naming the
// field, newer versions refused; every asset scene is a feasible grasp.
#include <QDir>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QtTest>

#include "grasp/FailureText.h"
#include "grasp/GraspTracker.h"
#include "scene/CollisionWorld.h"
#include "scene/MassProperties.h"
#include "scene/MeshLoader.h"
#include "scene/SceneChecks.h"
#include "scene/SceneIO.h"

using namespace trigrasp::scene;

namespace {

const std::string kAssets = std::string(TRIGRASP_SOURCE_DIR) + "/assets/scenes/";

std::string defaultText() {
    QFile f(QString::fromStdString(kAssets + "default.trigrasp.json"));
    if (!f.open(QIODevice::ReadOnly)) return {};
    return f.readAll().toStdString();
}

/// The default scene with one JSON edit applied by PATCH.
std::string edited(const std::function<void(QJsonObject&)>& patch) {
    QJsonObject root = QJsonDocument::fromJson(QByteArray::fromStdString(defaultText())).object();
    patch(root);
    return QJsonDocument(root).toJson().toStdString();
}

}  // namespace

class TestSceneIo : public QObject {
    Q_OBJECT
private slots:
    void roundTrip() {
        Scene s = parseScene(defaultText(), "default");
        s.object.centerOfMassOverride = Eigen::Vector3d(0.001, 0.002, 0.05);
        s.object.worldFromObject =
            Eigen::Translation3d(0.1, 0.2, 0.0) * Eigen::AngleAxisd(0.7, Eigen::Vector3d::UnitZ());
        s.externalWrench << 1, 2, 3, 0.1, 0.2, 0.3;
        BoxDesc box;
        box.halfExtents = {0.1, 0.2, 0.3};
        s.environment.boxes.push_back(box);
        const std::string text = serializeScene(s);
        const Scene back = parseScene(text, "round trip");
        for (int k = 0; k < 3; ++k) {
            QCOMPARE(back.contacts[k].position, s.contacts[k].position);
            QCOMPARE(back.contacts[k].normalInward, s.contacts[k].normalInward);
            QCOMPARE(back.fingers[k].capsuleRadius, s.fingers[k].capsuleRadius);
        }
        QCOMPARE(*back.object.centerOfMassOverride, *s.object.centerOfMassOverride);
        QCOMPARE(back.object.meshPath, s.object.meshPath);
        QVERIFY(back.object.worldFromObject.isApprox(s.object.worldFromObject, 1e-12));
        QVERIFY((back.externalWrench - s.externalWrench).norm() == 0);
        QCOMPARE(back.environment.boxes.size(), std::size_t(1));
        QCOMPARE(*back.object.massKg, 0.4);
        QCOMPARE(back.friction.mu0, 0.8);
    }

    void saveLoadSaveIsByteIdentical() {
        // A pose as a person writes it: an axis that is not unit length and a
        // negative angle; a box turned the same way.
        const std::string text = edited([](QJsonObject& r) {
            auto o = r["object"].toObject();
            const QJsonObject pose{{"position", QJsonArray{0.01, -0.02, 0.03}},
                                   {"rotation_axis_angle", QJsonArray{0.3, 0.5, 0.8, -2.7}}};
            o["pose"] = pose;
            r["object"] = o;
            auto e = r["environment"].toObject();
            e["boxes"] = QJsonArray{
                QJsonObject{{"pose", pose}, {"half_extents", QJsonArray{0.1, 0.2, 0.3}}}};
            r["environment"] = e;
        });
        const Scene first = parseScene(text, "written");
        const std::string save1 = serializeScene(first);
        const Scene second = parseScene(save1, "save 1");
        const std::string save2 = serializeScene(second);
        QCOMPARE(QString::fromStdString(save2), QString::fromStdString(save1));
        const QJsonObject saved =
            QJsonDocument::fromJson(QByteArray::fromStdString(save1)).object();
        QCOMPARE(saved["object"].toObject()["pose"].toObject()["rotation_axis_angle"].toArray(),
                 (QJsonArray{0.3, 0.5, 0.8, -2.7}));  // as written, not re-derived
        QVERIFY(second.object.worldFromObject.matrix() ==
                first.object.worldFromObject.matrix());  // bitwise
        QVERIFY(second.environment.boxes[0].worldFromBox.matrix() ==
                first.environment.boxes[0].worldFromBox.matrix());

        // An edited pose is written as the matrix's axis-angle; from the first
        // save on, the numbers reload and save unchanged.
        Scene moved = second;
        moved.object.worldFromObject.linear() =
            Eigen::AngleAxisd(1.1, Eigen::Vector3d(-1, 2, 0.5).normalized()).toRotationMatrix();
        const std::string edit1 = serializeScene(moved);
        const Scene edit1Loaded = parseScene(edit1, "edit 1");
        const std::string edit2 = serializeScene(edit1Loaded);
        QCOMPARE(QString::fromStdString(edit2), QString::fromStdString(edit1));
        QVERIFY(parseScene(edit2, "edit 2").object.worldFromObject.matrix() ==
                edit1Loaded.object.worldFromObject.matrix());
        // The reloaded rotation is the edited one to rounding (a few ulp of 1).
        QVERIFY(
            (edit1Loaded.object.worldFromObject.linear() - moved.object.worldFromObject.linear())
                .cwiseAbs()
                .maxCoeff() < 1e-15);
    }

    void saveIsAtomicAndLoadable() {
        QTemporaryDir dir;
        const std::string path = dir.filePath("a.trigrasp.json").toStdString();
        const Scene s = parseScene(defaultText(), "default");
        saveScene(s, path);
        QCOMPARE(serializeScene(loadScene(path)), serializeScene(s));
        QCOMPARE(QDir(dir.path()).entryList(QDir::Files).size(), 1);  // no temporary left behind
        QVERIFY_THROWS_EXCEPTION(SceneError,
                                 saveScene(s, dir.filePath("missing/dir/x.json").toStdString()));
    }

    void errorsNameTheField_data() {
        QTest::addColumn<QByteArray>("json");
        QTest::addColumn<QString>("field");
        auto row = [](const char* name, const std::function<void(QJsonObject&)>& patch,
                      const char* field) {
            QTest::newRow(name) << QByteArray::fromStdString(edited(patch)) << field;
        };
        row(
            "newer version", [](QJsonObject& r) { r["format"] = "trigrasp.scene/2"; }, "newer");
        row(
            "no format", [](QJsonObject& r) { r.remove("format"); }, "format: expected");
        row(
            "no mesh",
            [](QJsonObject& r) {
                auto o = r["object"].toObject();
                o.remove("mesh");
                r["object"] = o;
            },
            "object.mesh");
        row(
            "bad scale",
            [](QJsonObject& r) {
                auto o = r["object"].toObject();
                o["unit_scale"] = -1;
                r["object"] = o;
            },
            "object.unit_scale");
        row(
            "negative mass",
            [](QJsonObject& r) {
                auto o = r["object"].toObject();
                o["mass_kg"] = -2;
                r["object"] = o;
            },
            "object.mass_kg");
        row(
            "two contacts",
            [](QJsonObject& r) {
                auto a = r["contacts"].toArray();
                a.removeLast();
                r["contacts"] = a;
            },
            "contacts: expected an array of 3 contacts, got 2");
        row(
            "string position",
            [](QJsonObject& r) {
                auto a = r["contacts"].toArray();
                auto c = a[1].toObject();
                c["position"] = "x";
                a[1] = c;
                r["contacts"] = a;
            },
            "contacts[1].position");
        row(
            "zero normal",
            [](QJsonObject& r) {
                auto a = r["contacts"].toArray();
                auto c = a[2].toObject();
                c["normal"] = QJsonArray{0, 0, 0};
                a[2] = c;
                r["contacts"] = a;
            },
            "contacts[2].normal");
        row(
            "sf 1",
            [](QJsonObject& r) {
                r["friction"] = QJsonObject{{"mu0", 0.8}, {"safety_factor", 1.0}};
            },
            "friction.safety_factor");
        row(
            "fingers object", [](QJsonObject& r) { r["fingers"] = QJsonObject(); },
            "fingers: expected an array");
        row(
            "short capsule",
            [](QJsonObject& r) {
                auto a = r["fingers"].toArray();
                auto f = a[0].toObject();
                f["capsule_length"] = 0.01;
                a[0] = f;
                r["fingers"] = a;
            },
            "fingers[0].capsule_length");
        row(
            "wrench length",
            [](QJsonObject& r) {
                r["external_wrench"] = QJsonArray{1, 2};
            },
            "external_wrench: expected 6 entries, got 2");
        row(
            "table string",
            [](QJsonObject& r) {
                auto e = r["environment"].toObject();
                e["table"] = "yes";
                r["environment"] = e;
            },
            "environment.table");
        row(
            "box extents",
            [](QJsonObject& r) {
                auto e = r["environment"].toObject();
                e["boxes"] = QJsonArray{QJsonObject{{"half_extents", QJsonArray{1, 0, 1}}}};
                r["environment"] = e;
            },
            "environment.boxes[0].half_extents");
        row(
            "rotation",
            [](QJsonObject& r) {
                auto o = r["object"].toObject();
                o["pose"] = QJsonObject{{"rotation_axis_angle", QJsonArray{0, 0, 1, "a"}}};
                r["object"] = o;
            },
            "object.pose.rotation_axis_angle[3]");
        row(
            "hand without file",
            [](QJsonObject& r) {
                r["hand"] = QJsonObject{{"pose", QJsonObject()}};
            },
            "hand.file");
        row(
            "hand pose",
            [](QJsonObject& r) {
                r["hand"] = QJsonObject{{"file", "h.hand.json"},
                                        {"pose", QJsonObject{{"position", QJsonArray{0, 1}}}}};
            },
            "hand.pose.position");
        QTest::newRow("not json") << QByteArray("{ nope")
                                  << "test.trigrasp.json: expected valid JSON, got ";
        QTest::newRow("array") << QByteArray("[]") << "JSON object";
    }
    void errorsNameTheField() {
        QFETCH(QByteArray, json);
        QFETCH(QString, field);
        try {
            parseScene(json.toStdString(), "test.trigrasp.json");
            QFAIL("expected a SceneError");
        } catch (const SceneError& e) {
            QVERIFY2(QString(e.what()).contains(field), e.what());
        }
    }

    void errorsSayWhatCame_data() {
        QTest::addColumn<QByteArray>("json");
        QTest::addColumn<QString>("message");
        auto row = [](const char* name, const std::function<void(QJsonObject&)>& patch,
                      const char* message) {
            QTest::newRow(name) << QByteArray::fromStdString(edited(patch)) << message;
        };
        auto object = [](QJsonObject& r, const char* key, const QJsonValue& v) {
            auto o = r["object"].toObject();
            o[key] = v;
            r["object"] = o;
        };
        auto contact = [](QJsonObject& r, int i, const char* key, const QJsonValue& v) {
            auto a = r["contacts"].toArray();
            auto c = a[i].toObject();
            c[key] = v;
            a[i] = c;
            r["contacts"] = a;
        };
        auto finger = [](QJsonObject& r, const QJsonObject& f) {
            auto a = r["fingers"].toArray();
            a[0] = f;
            r["fingers"] = a;
        };
        row(
            "tiny negative mass", [&](QJsonObject& r) { object(r, "mass_kg", -1e-9); },
            "object.mass_kg: expected a positive number, got -1e-09");
        row(
            "scale", [&](QJsonObject& r) { object(r, "unit_scale", -0.001); },
            "object.unit_scale: expected a positive scale, got -0.001");
        row(
            "tiny capsule",
            [&](QJsonObject& r) {
                finger(r, {{"capsule_radius", 4e-7}, {"capsule_length", 7e-7}});
            },
            "fingers[0].capsule_length: expected at least twice capsule_radius, 8e-07, got 7e-07 "
            "(radius 4e-07)");
        row(
            "two numbers",
            [&](QJsonObject& r) {
                contact(r, 1, "position", QJsonArray{0.1, 0.2});
            },
            "contacts[1].position: expected an array of 3 numbers, got 2 numbers");
        row(
            "one number", [&](QJsonObject& r) { contact(r, 1, "position", QJsonArray{0.1}); },
            "contacts[1].position: expected an array of 3 numbers, got 1 number");
        row(
            "mixed array",
            [&](QJsonObject& r) {
                contact(r, 1, "position", QJsonArray{0.1, "y"});
            },
            "contacts[1].position: expected an array of 3 numbers, got an array of 2 entries");
        row(
            "number for a vector", [&](QJsonObject& r) { contact(r, 0, "normal", 0.5); },
            "contacts[0].normal: expected an array of 3 numbers, got 0.5");
        row(
            "zero normal",
            [&](QJsonObject& r) {
                contact(r, 2, "normal", QJsonArray{0, 0, 0});
            },
            "contacts[2].normal: expected a non-zero normal, got [0, 0, 0]");
        row(
            "mu0",
            [](QJsonObject& r) {
                r["friction"] = QJsonObject{{"mu0", -0.25}, {"safety_factor", 0.9}};
            },
            "friction.mu0: expected a positive number, got -0.25");
        row(
            "sf 1",
            [](QJsonObject& r) {
                r["friction"] = QJsonObject{{"mu0", 0.8}, {"safety_factor", 1.0}};
            },
            "friction.safety_factor: expected a number strictly between 0 and 1, got 1");
        row(
            "box extents",
            [](QJsonObject& r) {
                auto e = r["environment"].toObject();
                e["boxes"] = QJsonArray{QJsonObject{{"half_extents", QJsonArray{1, 0, 0.125}}}};
                r["environment"] = e;
            },
            "environment.boxes[0].half_extents: expected three positive numbers, got [1, 0, "
            "0.125]");
        row(
            "zero axis",
            [&](QJsonObject& r) {
                object(r, "pose", QJsonObject{{"rotation_axis_angle", QJsonArray{0, 0, 0, 1}}});
            },
            "object.pose.rotation_axis_angle: expected a non-zero axis, got [0, 0, 0]");
        row(
            "three rotation numbers",
            [&](QJsonObject& r) {
                object(r, "pose", QJsonObject{{"rotation_axis_angle", QJsonArray{0, 0, 1}}});
            },
            "object.pose.rotation_axis_angle: expected [x, y, z, angle_rad], got 3 numbers");
        row(
            "table number",
            [](QJsonObject& r) {
                auto e = r["environment"].toObject();
                e["table"] = 1;
                r["environment"] = e;
            },
            "environment.table: expected true or false, got 1");
        row(
            "format string", [](QJsonObject& r) { r["format"] = "trigrasp.scene/0"; },
            "format: expected \"trigrasp.scene/1\", got \"trigrasp.scene/0\"");
        row(
            "mesh number", [&](QJsonObject& r) { object(r, "mesh", 3); },
            "object.mesh: expected a file path, got 3");
        QTest::newRow("empty file")
            << QByteArray()
            << "test.trigrasp.json: expected a scene document (a JSON object), got an empty file";
        QTest::newRow("white space") << QByteArray(" \n\t")
                                     << "test.trigrasp.json: expected a scene document (a JSON "
                                        "object), got only white space";
        QTest::newRow("array")
            << QByteArray("[1]")
            << "test.trigrasp.json: expected a JSON object at the top level, got an array";
        QTest::newRow("syntax")
            << QByteArray("{\n  \"format\": x\n}")
            << "test.trigrasp.json: expected valid JSON, got illegal number at line 2, column 13";
    }
    void errorsSayWhatCame() {
        QFETCH(QByteArray, json);
        QFETCH(QString, message);
        try {
            parseScene(json.toStdString(), "test.trigrasp.json");
            QFAIL("expected a SceneError");
        } catch (const SceneError& e) {
            QCOMPARE(QString(e.what()), message);
        }
    }

    void handIsOptionalAndRoundTrips() {
        const Scene withHand = parseScene(defaultText(), "default");
        QVERIFY(withHand.hand);
        QCOMPARE(withHand.hand->filePath, std::string("../hands/trihand.hand.json"));
        QCOMPARE(withHand.hand->worldFromHand.translation().z(), 0.17);
        // palm down: the hand's z (towards the fingers) points down in the world
        QVERIFY((withHand.hand->worldFromHand.linear() * Eigen::Vector3d::UnitZ() -
                 Eigen::Vector3d(0, 0, -1))
                    .norm() < 1e-6);
        const Scene back = parseScene(serializeScene(withHand), "round trip");
        QVERIFY(back.hand &&
                back.hand->worldFromHand.matrix() == withHand.hand->worldFromHand.matrix());
        QCOMPARE(serializeScene(back), serializeScene(withHand));
        const Scene older = parseScene(edited([](QJsonObject& r) { r.remove("hand"); }), "older");
        QVERIFY(!older.hand);
        QVERIFY(!QString::fromStdString(serializeScene(older)).contains("\"hand\""));
        QCOMPARE(
            QDir::cleanPath(QString::fromStdString(resolveHandPath(withHand, "/a/scenes/x.json"))),
            QString("/a/hands/trihand.hand.json"));
        QCOMPARE(resolveHandPath(older, "/a/scenes/x.json"), std::string());
    }

    void meshPathIsRelativeToTheScene() {
        Scene s;
        s.object.meshPath = "../meshes/can.obj";
        QCOMPARE(QDir::cleanPath(QString::fromStdString(resolveMeshPath(s, "/a/scenes/x.json"))),
                 QString("/a/meshes/can.obj"));
        s.object.meshPath = "/abs/m.stl";
        QCOMPARE(resolveMeshPath(s, "/a/scenes/x.json"), std::string("/abs/m.stl"));
    }

    void assetScenesAreFeasibleAndClear_data() {
        QTest::addColumn<QString>("name");
        for (const auto& f : QDir(QString::fromStdString(kAssets)).entryList({"*.trigrasp.json"}))
            QTest::newRow(qPrintable(f)) << f;
    }
    void assetScenesAreFeasibleAndClear() {
        QFETCH(QString, name);
        const std::string path = kAssets + name.toStdString();
        const Scene s = loadScene(path);
        const auto loaded = loadSceneMesh(s, path);
        QVERIFY(loaded.mesh->watertight);
        const auto contactWarnings =
            checkContacts(s, BulletMesh(loaded.mesh));  // contacts on the surface, normals in
        QVERIFY2(contactWarnings.empty(),
                 contactWarnings.empty() ? "" : contactWarnings.front().english().c_str());
        const MassProperties props = computeMassProperties(*loaded.mesh);
        trigrasp::grasp::GraspSpec spec;
        spec.contacts = s.contacts;
        spec.friction = s.friction;
        spec.maxForceNewton =
            std::array<double, 3>{*s.fingers[0].maxForceNewton, *s.fingers[1].maxForceNewton,
                                  *s.fingers[2].maxForceNewton};
        const trigrasp::grasp::GraspTracker tracker(spec);
        QVERIFY2(tracker.initial().feasible, tracker.initial().reason.english().c_str());
        // Holding the object against its weight at the initial grasp (object frame = world at
        // identity pose).
        trigrasp::grasp::ForceSolution sol;
        trigrasp::grasp::Triple tips;
        for (int k = 0; k < 3; ++k) tips[k] = s.contacts[k].position;
        tracker.update(tips, sceneWrenchWorld(s, props), sol);
        QVERIFY2(sol.feasible, trigrasp::grasp::explainFailure(sol, spec).english().c_str());
        CollisionWorld world(std::make_shared<BulletMesh>(loaded.mesh), s.environment, s.fingers);
        const auto& pairs =
            world.query(s.object.worldFromObject, fingerPoses(s, s.object.worldFromObject));
        for (const auto& p : pairs)
            qWarning("%s - %s: %.5f m", describe(p.a).c_str(), describe(p.b).c_str(), p.depth);
        QVERIFY(pairs.empty());
        for (int k = 0; k < 3; ++k) {  // contacts lie on the surface
            const auto& c = s.contacts[k];
            QVERIFY(c.position.z() > loaded.mesh->boundsMin.z() &&
                    c.position.z() < loaded.mesh->boundsMax.z());
        }
    }
};

QTEST_GUILESS_MAIN(TestSceneIo)
#include "tst_scene_io.moc"
