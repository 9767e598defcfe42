// The scene document: round trip, atomic save, validation errors naming the
// field, newer versions refused; every asset scene is a feasible grasp.
#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QtTest>
#include <type_traits>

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

QJsonValue changed(const QJsonValue& v, QStringList path, const QJsonValue& to);

/// C (an object or an array) with its entry KEY changed at REST (see changed()).
template <class Container, class Key>
QJsonValue changedIn(Container c, const Key& key, const QStringList& rest, const QJsonValue& to) {
    if (!rest.isEmpty())
        c[key] = changed(c[key], rest, to);
    else if (!to.isUndefined())
        c[key] = to;
    else if constexpr (std::is_same_v<Container, QJsonArray>)
        c.removeAt(key);
    else
        c.remove(key);
    return c;
}

/// V with the value at PATH (a JSON pointer's parts) set to TO, or removed
/// when TO is undefined.
QJsonValue changed(const QJsonValue& v, QStringList path, const QJsonValue& to) {
    const QString key = path.takeFirst();
    if (v.isArray()) return changedIn(v.toArray(), key.toLongLong(), path, to);
    return changedIn(v.toObject(), key, path, to);
}

/// The columns "json" and TABLE, and the rows of the table TABLE of
/// tests/data/scenes/edits-refused.json: the default scene with the row's
/// edit, and the row's TABLE entry (what the error must say).
void refusedEditRows(const char* table) {
    QTest::addColumn<QByteArray>("json");
    QTest::addColumn<QString>(table);
    QFile f(QStringLiteral(TRIGRASP_SOURCE_DIR "/tests/data/scenes/edits-refused.json"));
    if (!f.open(QIODevice::ReadOnly)) qFatal("cannot read %s", qPrintable(f.fileName()));
    const QJsonObject tables = QJsonDocument::fromJson(f.readAll()).object();
    for (const QJsonValue& v : tables[QLatin1String(table)].toArray()) {
        const QJsonObject row = v.toObject();
        const bool remove = row.contains("remove");
        const QStringList path =
            row[remove ? "remove" : "set"].toString().split('/', Qt::SkipEmptyParts);
        const QJsonValue to = remove ? QJsonValue(QJsonValue::Undefined) : row["to"];
        QTest::newRow(qPrintable(row["row"].toString()))
            << QByteArray::fromStdString(
                   edited([&](QJsonObject& r) { r = changed(r, path, to).toObject(); }))
            << row[QLatin1String(table)].toString();
    }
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
        // Made in place: GCC 12 at -O2 under the sanitizers takes the copy of a
        // box's empty optional for a read of uninitialised storage.
        s.environment.boxes.emplace_back().halfExtents = {0.1, 0.2, 0.3};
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
        refusedEditRows("field");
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
        refusedEditRows("message");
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
