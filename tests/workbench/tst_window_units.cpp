// The object's unit in the main window: a wrong guess is corrected as one
// undoable edit, a custom unit is shown, an impossible one refused.
#include <QCheckBox>
#include <QComboBox>
#include <QDockWidget>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QMenu>
#include <QMessageBox>
#include <QScrollArea>
#include <QSettings>
#include <QSplitter>
#include <QStatusBar>
#include <QStatusTipEvent>
#include <QSurfaceFormat>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QUndoStack>
#include <QtTest>

#include "../support/WindowFixture.h"
#include "AssetsDir.h"
#include "Autosave.h"
#include "EditController.h"
#include "FileController.h"
#include "MainWindow.h"
#include "RecentFiles.h"
#include "document/GraspDocument.h"
#include "panels/ClassroomPanel.h"
#include "panels/NumberField.h"
#include "panels/ParametersPanel.h"
#include "panels/PlotsPanel.h"
#include "panels/ResultsPanel.h"
#include "panels/SolutionHistory.h"
#include "scene/MeshLoader.h"
#include "scene/MeshTree.h"
#include "scene/SceneIO.h"
#include "viewport/Camera.h"
#include "viewport/OffscreenView.h"
#include "viewport/Viewport.h"

using namespace trigrasp;
using test::editMu;
using test::loadDefault;
using widgets::GraspDocument;

namespace {

const char* const kScene = test::kDefaultScene;

/// The OBJ text of a box from (-X, -Y, -Z) to (X, Y, Z), its faces as quads.
QByteArray boxObj(const QByteArray& x, const QByteArray& y, const QByteArray& z) {
    const QByteArray minus("-");
    QByteArray obj;
    for (const QByteArray& zs : {minus + z, z})  // the bottom, then the top
        for (const char* c : {"--", "+-", "++", "-+"})
            obj += "v " + (c[0] == '-' ? minus + x : x) + ' ' + (c[1] == '-' ? minus + y : y) +
                   ' ' + zs + '\n';
    return obj + "f 1 2 6 5\nf 2 3 7 6\nf 3 4 8 7\nf 4 1 5 8\nf 1 4 3 2\nf 5 6 7 8\n";
}

}  // namespace

class WindowUnits : public test::WindowSuite {
    Q_OBJECT

private slots:
    // A mesh whose unit was guessed wrong is corrected in Parameters >
    // Object > Unit of the mesh file, as one undoable edit: a box 4 x 3 x 2
    // inches is guessed as centimetres (4 units across) and set to inches.
    // The mesh is then the file's at 0.0254 m per unit, still resting on the
    // table where it stood, the contacts are the same points of the surface
    // (scaled with the object, normals unchanged), undo gives back the very
    // mesh, contacts and poses, and the unit is saved. Before, the unit could
    // only be changed by editing the scene file.
    void wrongUnitGuessIsCorrected() {
        const QString path = test::scratch("box4in.obj");
        {
            QFile f(path);
            QVERIFY(f.open(QIODevice::WriteOnly));
            f.write(boxObj("2", "1.5", "1"));
        }
        doc = loadDefault();
        app::MainWindow w(doc.get(), nullptr, test::scratch("recovery-unit"));
        w.show();
        QVERIFY(w.openScene(path));
        QCOMPARE(doc->scene().object.unitScale, 0.01);  // the guess
        QVERIFY(doc->hasSolution());
        auto* unit = w.parameters()->findChild<QComboBox*>("unit");
        QVERIFY2(unit, "the parameters panel has no unit chooser");
        QCOMPARE(unit->currentData().toDouble(), 0.01);
        auto* size = w.parameters()->findChild<QLabel*>("size");
        QVERIFY(size);

        constexpr double eps = std::numeric_limits<double>::epsilon();
        const scene::MeshPtr meshBefore = doc->mesh();
        const std::vector<Eigen::Vector3d> verticesBefore = meshBefore->vertices;
        const scene::Scene before = doc->scene();
        const Eigen::Isometry3d poseBefore = doc->worldFromObject();
        const double kBefore = doc->solution().k;
        const QString sizeBefore = size->text();
        // World bounding box of the mesh at the scene's pose.
        const auto worldBox = [](const GraspDocument& d) {
            Eigen::AlignedBox3d box;
            for (const Eigen::Vector3d& v : d.mesh()->vertices)
                box.extend(d.scene().object.worldFromObject * v);
            return box;
        };
        const Eigen::AlignedBox3d boxBefore = worldBox(*doc);
        const auto surfaceDistances = [](const GraspDocument& d) {
            const scene::MeshTree tree(*d.mesh());
            std::array<double, 3> out{};
            Eigen::Vector3d a, b;
            for (int i = 0; i < 3; ++i)
                out[i] = tree.nearestToSegment(d.scene().contacts[i].position,
                                               d.scene().contacts[i].position, a, b);
            return out;
        };
        const std::array<double, 3> distanceBefore = surfaceDistances(*doc);

        const int inch = unit->findData(0.0254);
        QVERIFY(inch >= 0);
        QVERIFY2(w.statusBar()->currentMessage().contains("guessed"),
                 qPrintable(w.statusBar()->currentMessage()));
        unit->setCurrentIndex(inch);
        emit unit->activated(inch);
        QCOMPARE(doc->scene().object.unitScale, 0.0254);
        // The guess the user just corrected is no longer said (it stayed for its 20 s).
        QVERIFY2(!w.statusBar()->currentMessage().contains("guessed"),
                 qPrintable(w.statusBar()->currentMessage()));
        QCOMPARE(w.undoStack()->count(), 1);
        QVERIFY2(w.undoStack()->text(0).contains("inch"), qPrintable(w.undoStack()->text(0)));
        QVERIFY(w.files()->isModified());
        QVERIFY(doc->hasSolution());
        QVERIFY(size->text() != sizeBefore);

        // The size is the file's in inches: each coordinate divided by 0.01
        // and multiplied by 0.0254 (two roundings, each within half an ulp)
        // against the loader's one product: within 2 ulp of the coordinate.
        const auto inches = scene::loadMesh(path.toStdString(), 0.0254);
        const std::vector<Eigen::Vector3d>& expected = inches.mesh->vertices;
        QCOMPARE(doc->mesh()->vertices.size(), expected.size());
        for (std::size_t i = 0; i < expected.size(); ++i)
            QVERIFY2((doc->mesh()->vertices[i] - expected[i]).cwiseAbs().maxCoeff() <=
                         2 * eps * expected[i].cwiseAbs().maxCoeff(),
                     qPrintable(QString("vertex %1").arg(i)));
        const Eigen::Vector3d extent = doc->mesh()->boundsMax - doc->mesh()->boundsMin;
        QVERIFY2((extent - Eigen::Vector3d(4, 3, 2) * 0.0254).norm() <= 8 * eps * extent.norm(),
                 qPrintable(QString("%1 %2 %3").arg(extent.x()).arg(extent.y()).arg(extent.z())));
        // Still resting on the table, centred where it stood: the world
        // coordinates involved are below 0.06 m, a few roundings of them
        // stay under 8 ulp of 0.1 m.
        const Eigen::AlignedBox3d boxAfter = worldBox(*doc);
        const double tol = 8 * eps * 0.1;
        QVERIFY2(std::abs(boxAfter.min().z()) <= tol,
                 qPrintable(QString::number(boxAfter.min().z())));
        QVERIFY(std::abs(boxBefore.min().z()) <= tol);
        QVERIFY((boxAfter.center() - boxBefore.center()).head<2>().norm() <= tol);
        QVERIFY(boxAfter.sizes().isApprox(boxBefore.sizes() * 2.54, 1e-14));
        QVERIFY(doc->worldFromObject().linear() == poseBefore.linear());

        // The contacts are the same points of the surface at the new size:
        // scaled as the vertices were, normals unchanged. Picked by Bullet in
        // single precision they lay within DISTANCEBEFORE of the surface; now
        // within 2.54 times that, plus the rescaling's 2 ulp of 0.06 m.
        const std::array<double, 3> distanceAfter = surfaceDistances(*doc);
        for (int i = 0; i < 3; ++i) {
            const grasp::Contact& c = doc->scene().contacts[i];
            QVERIFY(c.position.isApprox(before.contacts[i].position * 2.54, 4 * eps));
            QCOMPARE(c.normalInward, before.contacts[i].normalInward);
            QVERIFY2(distanceAfter[i] <= 2.54 * distanceBefore[i] + 4 * eps * 0.06,
                     qPrintable(QString("contact %1: %2 m from the surface, %3 m before")
                                    .arg(i)
                                    .arg(distanceAfter[i])
                                    .arg(distanceBefore[i])));
            QVERIFY(distanceBefore[i] <
                    1e-6);  // float picking: micrometres at most on a 10 cm object
        }
        QVERIFY2(doc->contactWarnings().isEmpty(), qPrintable(doc->contactWarnings().join("; ")));
        const scene::Scene inInches = doc->scene();
        const double kInches = doc->solution().k;

        // Undo: exactly what was there, the unit shown again.
        w.undoStack()->undo();
        QCOMPARE(doc->scene().object.unitScale, 0.01);
        QCOMPARE(doc->mesh(), meshBefore);
        QVERIFY(doc->mesh()->vertices == verticesBefore);
        for (int i = 0; i < 3; ++i) {
            QCOMPARE(doc->scene().contacts[i].position, before.contacts[i].position);
            QCOMPARE(doc->scene().contacts[i].normalInward, before.contacts[i].normalInward);
        }
        QVERIFY(doc->scene().object.worldFromObject.matrix() ==
                before.object.worldFromObject.matrix());
        QVERIFY(doc->worldFromObject().matrix() == poseBefore.matrix());
        QCOMPARE(doc->solution().k, kBefore);
        QCOMPARE(unit->currentData().toDouble(), 0.01);
        QCOMPARE(size->text(), sizeBefore);
        QVERIFY(!w.files()->isModified());
        w.undoStack()->redo();
        QCOMPARE(doc->scene().object.unitScale, 0.0254);
        QCOMPARE(scene::serializeScene(doc->scene()), scene::serializeScene(inInches));
        QCOMPARE(doc->solution().k, kInches);
        QCOMPARE(unit->currentData().toDouble(), 0.0254);

        // Saved and opened again: in inches, the mesh the file's at 0.0254.
        const QString saved = test::scratch("unit/box4in.trigrasp.json");
        QDir().mkpath(test::scratch("unit"));
        QString error;
        QVERIFY2(w.files()->save(saved, &error), qPrintable(error));
        QCOMPARE(scene::loadScene(saved.toStdString()).object.unitScale, 0.0254);
        GraspDocument reopened;
        app::MainWindow w2(&reopened, nullptr, test::scratch("recovery-unit2"));
        QVERIFY2(w2.openScene(saved), qPrintable(saved));
        QCOMPARE(reopened.scene().object.unitScale, 0.0254);
        QVERIFY(reopened.mesh()->vertices == expected);
        for (int i = 0; i < 3; ++i)
            QCOMPARE(reopened.scene().contacts[i].position, inInches.contacts[i].position);
        QCOMPARE(w2.parameters()->findChild<QComboBox*>("unit")->currentData().toDouble(), 0.0254);
        // The same grasp on a mesh within 2 ulp of it: k to far better than 1e-9.
        QVERIFY(reopened.hasSolution());
        QVERIFY2(std::abs(reopened.solution().k - kInches) <= 1e-9 * std::abs(kInches),
                 qPrintable(QString("%1 vs %2").arg(reopened.solution().k).arg(kInches)));
    }

    // A scene's unit_scale that is no named unit is shown as its number, and
    // a unit the grasp cannot be computed at is refused, said, and changes
    // nothing. The scene is made for it: 0.5 m per unit, its contacts
    // 1.7e-69 m apart (the grasp is computed down to 1e-70 m), so
    // millimetres (0.002 times smaller) would put them under that.
    void customUnitIsShownAndAnImpossibleOneRefused() {
        const QString mesh = test::scratch("halfmetre.obj");
        {
            QFile f(mesh);
            QVERIFY(f.open(QIODevice::WriteOnly));
            f.write(boxObj("0.04", "0.03", "0.02"));
        }
        scene::Scene s = scene::loadScene(kScene);
        s.object.meshPath = mesh.toStdString();
        s.object.unitScale = 0.5;
        for (int i = 0; i < 3; ++i) {
            const double a = 2 * M_PI * i / 3;
            const Eigen::Vector3d out(std::cos(a), std::sin(a), 0);
            s.contacts[i] = {1e-69 * out, -out};
        }
        const QString path = test::scratch("tiny-grasp.trigrasp.json");
        scene::saveScene(s, path.toStdString());
        doc = loadDefault();
        app::MainWindow w(doc.get(), nullptr, test::scratch("recovery-custom-unit"));
        w.show();
        QVERIFY(w.openScene(path));
        QVERIFY(doc->tracker());  // the grasp is computed
        auto* unit = w.parameters()->findChild<QComboBox*>("unit");
        QVERIFY2(unit, "the parameters panel has no unit chooser");
        QCOMPARE(unit->currentText(), QStringLiteral("custom: 0.5 m per unit"));
        QCOMPARE(unit->currentData().toDouble(), 0.5);

        const std::string sceneBefore = scene::serializeScene(doc->scene());
        const scene::MeshPtr meshBefore = doc->mesh();
        const Eigen::Isometry3d poseBefore = doc->worldFromObject();
        QString said;
        connect(w.edits(), &app::EditController::editRefused, this,
                [&](const QString& r) { said = r; });
        const int mm = unit->findData(0.001);
        QVERIFY(mm >= 0);
        unit->setCurrentIndex(mm);
        emit unit->activated(mm);
        QVERIFY2(
            said.contains("was not applied") && said.contains("contacts: expected points between"),
            qPrintable(said));
        QCOMPARE(w.statusBar()->currentMessage(), said);
        QCOMPARE(scene::serializeScene(doc->scene()), sceneBefore);
        QCOMPARE(doc->mesh(), meshBefore);
        QVERIFY(doc->worldFromObject().matrix() == poseBefore.matrix());
        QVERIFY(doc->tracker());
        QCOMPARE(w.undoStack()->count(), 0);
        QVERIFY(!w.files()->isModified());
        QCOMPARE(unit->currentData().toDouble(), 0.5);  // the chooser shows the unit that stayed

        // Metres are fine (twice as large); undone, the custom scale is back.
        const int m = unit->findData(1.0);
        unit->setCurrentIndex(m);
        emit unit->activated(m);
        QCOMPARE(doc->scene().object.unitScale, 1.0);
        QCOMPARE(unit->findData(0.5), -1);  // no custom item once the scale is a named one
        w.undoStack()->undo();
        QCOMPARE(scene::serializeScene(doc->scene()), sceneBefore);
        QCOMPARE(unit->currentText(), QStringLiteral("custom: 0.5 m per unit"));
    }
};

TRIGRASP_WINDOW_MAIN(WindowUnits)
#include "tst_window_units.moc"
