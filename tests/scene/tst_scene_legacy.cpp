// Scene files written by older versions of TriGrasp still open: the bundled
// scenes as they were first committed and as they stood before the one JSON
// reader (core/json) replaced the scene reader's own checks, kept verbatim
// in tests/data/scenes/legacy/NAME-COMMIT.trigrasp.json. Each parses, its
// mesh loads from where the bundled scenes live (the files name it relative
// to assets/scenes), its grasp is computed, and a save and re-read keeps it.
// The bundled scenes of today open the same way.
#include <QDir>
#include <QFile>
#include <QtTest>

#include "grasp/GraspTracker.h"
#include "scene/SceneIO.h"

using namespace trigrasp::scene;

namespace {

const QString kLegacy = QStringLiteral(TRIGRASP_SOURCE_DIR "/tests/data/scenes/legacy/");
const QString kAssets = QStringLiteral(TRIGRASP_SOURCE_DIR "/assets/scenes/");

std::string readText(const QString& path) {
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly)) qFatal("cannot read %s", qPrintable(path));
    return f.readAll().toStdString();
}

}  // namespace

class TestSceneLegacy : public QObject {
    Q_OBJECT
private slots:
    void everySceneOpens_data() {
        QTest::addColumn<QString>("path");
        int legacy = 0;
        for (const QString& f : QDir(kLegacy).entryList({"*.trigrasp.json"})) {
            QTest::newRow(qPrintable("legacy/" + f)) << kLegacy + f;
            ++legacy;
        }
        for (const QString& f : QDir(kAssets).entryList({"*.trigrasp.json"}))
            QTest::newRow(qPrintable("assets/" + f)) << kAssets + f;
        // The folder is read, not assumed: an empty one would pass nothing.
        QVERIFY(legacy >= 7);
    }
    void everySceneOpens() {
        QFETCH(QString, path);
        Scene s;
        try {
            s = parseScene(readText(path), path.toStdString());
        } catch (const SceneError& e) {
            QFAIL(e.what());
        }
        // Mesh paths are relative to assets/scenes, where these files lived.
        const std::string where = (kAssets + QFileInfo(path).fileName()).toStdString();
        MeshLoadResult loaded;
        try {
            loaded = loadSceneMesh(s, where);
        } catch (const std::exception& e) {
            QFAIL(e.what());
        }
        QVERIFY(loaded.mesh && !loaded.mesh->triangles.empty());
        trigrasp::grasp::GraspSpec spec;
        spec.contacts = s.contacts;
        spec.friction = s.friction;
        const trigrasp::grasp::GraspTracker tracker(spec);
        QVERIFY2(tracker.initial().feasible, tracker.initial().reason.english().c_str());
        // Written again in today's format, it reads back the same.
        const Scene again = parseScene(serializeScene(s), "again");
        QCOMPARE(serializeScene(again), serializeScene(s));
        for (int k = 0; k < 3; ++k) {
            QCOMPARE(again.contacts[k].position, s.contacts[k].position);
            QCOMPARE(again.contacts[k].normalInward, s.contacts[k].normalInward);
        }
        QCOMPARE(again.friction.mu0, s.friction.mu0);
    }
};

QTEST_GUILESS_MAIN(TestSceneLegacy)
#include "tst_scene_legacy.moc"
