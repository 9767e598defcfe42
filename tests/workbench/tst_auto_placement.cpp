// Automatic placement keeps only grasps that are feasible and collide with
// nothing, or says why none does; a colliding grasp never reads just
// "Feasible: yes". Before, opening bracket.off as a bare mesh put finger 1
// 3.0 mm into the object while the Results panel said "yes".
#include <QtTest>

#include "document/GraspDocument.h"
#include "panels/ResultsPanel.h"

using namespace trigrasp;
using widgets::GraspDocument;

namespace {

const QString kMeshes = QStringLiteral(TRIGRASP_SOURCE_DIR "/assets/meshes/");
const QString kDefaultScene =
    QStringLiteral(TRIGRASP_SOURCE_DIR "/assets/scenes/default.trigrasp.json");

QString collisionsOf(const GraspDocument& doc) {
    QStringList out;
    for (const auto& c : doc.collisions()) out << GraspDocument::collisionText(c);
    return out.join("; ");
}

}  // namespace

class AutoPlacement : public QObject {
    Q_OBJECT
private slots:
    void initTestCase() { QLocale::setDefault(QLocale::c()); }

    // Every bundled mesh opened on its own, as a foreign file would be.
    void bareMeshGetsAGraspThatHolds_data() {
        QTest::addColumn<QString>("file");
        for (const char* f : {"bracket.off", "can.obj", "box.stl", "sphere.ply", "mug.gltf",
                              "screwdriver.glb", "torus.stl"})
            QTest::newRow(f) << f;
    }
    void bareMeshGetsAGraspThatHolds() {
        QFETCH(QString, file);
        GraspDocument doc;
        QString error;
        QStringList warnings;
        QVERIFY2(doc.loadMesh(kMeshes + file, &error, &warnings), qPrintable(error));
        QCOMPARE(doc.placedContacts(), 3);
        QVERIFY2(warnings.isEmpty(), qPrintable(warnings.join("; ")));
        QVERIFY2(doc.collisions().empty(), qPrintable(collisionsOf(doc)));
        QVERIFY2(doc.hasSolution() && doc.solution().feasible, qPrintable(doc.graspError()));
        QVERIFY(doc.graspOk());
    }

    // A box around the whole object: every finger collides wherever it goes.
    void noPlacementSaysWhy() {
        GraspDocument doc;
        QString error;
        QVERIFY2(doc.loadScene(kDefaultScene, &error), qPrintable(error));
        scene::Scene s = doc.scene();
        scene::BoxDesc box;
        box.worldFromBox.translation() = Eigen::Vector3d(0, 0, 0.06);
        box.halfExtents = Eigen::Vector3d(0.3, 0.3, 0.3);
        s.environment.boxes.push_back(box);
        doc.setScene(s);
        const auto before = doc.scene().contacts;
        QVERIFY(!doc.autoPlaceContacts(&error));
        QVERIFY2(error.contains("collide") && error.contains("box 1"), qPrintable(error));
        QVERIFY2(error.contains(QRegularExpression("none of the \\d+ placements tried works")),
                 qPrintable(error));
        for (int j = 0; j < 3; ++j) QCOMPARE(doc.scene().contacts[j].position, before[j].position);
        // The document's collisions are those of its own contacts again, not the last candidate's.
        QVERIFY(!doc.collisions().empty());
    }

    // A feasible grasp whose finger is in the object reads the collision too.
    void feasibleButCollidingSaysSo() {
        GraspDocument doc;
        QString error;
        QVERIFY2(doc.loadScene(kDefaultScene, &error), qPrintable(error));
        scene::Scene s = doc.scene();
        // The capsules are the fingers of a scene without a hand (with one, its links are).
        s.hand.reset();
        scene::BoxDesc box;  // a box through finger 1's capsule, away from the object
        box.worldFromBox.translation() =
            s.object.worldFromObject * (s.contacts[0].position - 0.05 * s.contacts[0].normalInward);
        box.halfExtents = Eigen::Vector3d::Constant(0.01);
        s.environment.boxes.push_back(box);
        doc.setScene(s);
        QVERIFY(doc.hasSolution() && doc.solution().feasible);
        QVERIFY(!doc.collisions().empty());
        widgets::ResultsPanel panel;
        panel.showDocument(&doc);
        const QString feasible = panel.summaryText("feasible");
        QVERIFY2(feasible != "yes", qPrintable(feasible));
        QVERIFY2(feasible.startsWith("yes, but finger 1 collides with box 1"),
                 qPrintable(feasible));
    }
};

QTEST_MAIN(AutoPlacement)
#include "tst_auto_placement.moc"
