// The main window's files: a scene survives save and load, bare meshes are
// opened with their unit guessed and their warnings said, autosave brings
// the work back after a crash (and only then), exports and the scene camera.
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
using test::Fingerprint;
using test::loadDefault;
using test::print;
using widgets::GraspDocument;

namespace {

const char* const kScene = test::kDefaultScene;

}  // namespace

class WindowFiles : public test::WindowSuite {
    Q_OBJECT

private slots:
    void saveAndLoadRoundTrip() {
        app::MainWindow w(doc.get(), nullptr, test::scratch("save"));
        editMu(w, 0.7);
        w.edits()->translate({0.0, 0.0, 0.02});
        QVERIFY(w.files()->isModified());
        const QString path = test::scratch("saved/grasp.trigrasp.json");
        QDir().mkpath(test::scratch("saved"));
        QString error;
        QVERIFY2(w.files()->save(path, &error), qPrintable(error));
        QVERIFY(!w.files()->isModified());
        const std::string written = scene::serializeScene(scene::loadScene(path.toStdString()));
        const std::string expected = scene::serializeScene(w.files()->sceneFor(path));
        if (written != expected)
            qWarning("written:\n%s\nexpected:\n%s", written.c_str(), expected.c_str());
        QCOMPARE(written, expected);

        GraspDocument reopened;
        app::MainWindow w2(&reopened, nullptr, test::scratch("save2"));
        QVERIFY2(w2.files()->open(path, &error), qPrintable(error));
        QCOMPARE(reopened.scene().friction.mu0, 0.7);
        QVERIFY(reopened.hasSolution());
        doc->resetPose();
        QVERIFY(std::abs(reopened.solution().k - doc->solution().k) < 1e-12);
        w.undoStack()->setClean();
    }

    void autosaveRecoversAfterACrash() {
        const QString folder = test::scratch("recovery");
        Fingerprint before{};
        {
            doc = loadDefault();
            auto* w = new app::MainWindow(doc.get(), nullptr, folder);
            editMu(*w, 0.65);
            w->edits()->rotate({1, 0, 0}, 0.3);
            before = print(*doc);
            QString error;
            QVERIFY2(w->autosave()->writeNow(&error), qPrintable(error));
            delete w;  // a crash: no closeEvent, the recovery files stay
        }
        GraspDocument fresh;
        QString error;
        QVERIFY(fresh.loadScene(kScene, &error));
        app::MainWindow w(&fresh, nullptr, folder);
        QVERIFY(w.autosave()->hasRecovery());
        QVERIFY(w.autosave()->recoveredFrom().endsWith("default.trigrasp.json"));
        QVERIFY2(w.autosave()->recover(&error), qPrintable(error));
        QVERIFY(print(fresh) == before || std::abs(fresh.solution().k - before.k) < 1e-12);
        QCOMPARE(fresh.scene().friction.mu0, 0.65);
        QVERIFY(fresh.worldFromObject().matrix().isApprox(before.pose, 1e-15));
        QVERIFY(w.files()->isModified());
        // The recovery file is removed at the next save: not a recent file.
        for (const QString& f : w.files()->recent()->files())
            QVERIFY2(!f.startsWith(folder), qPrintable(f));
        w.autosave()->discard();
        QVERIFY(!w.autosave()->hasRecovery());
    }

    // File > Open of a bare mesh guesses its unit as trigrasp --mesh and
    // trigrasp-cli mesh do, rests it on the table, places the contacts, and
    // says the unit; an open surface is said too (its volume and mass are
    // not those of a solid). A 4-unit box opened as 4 mm and sat half inside
    // the table, and the warning was dropped.
    void openMeshGuessesUnitsAndSaysWarnings() {
        const QString closed = test::scratch("box4.obj"), open = test::scratch("open4.obj");
        const char* vertices =
            "v -2 -1.5 -1\nv 2 -1.5 -1\nv 2 1.5 -1\nv -2 1.5 -1\n"
            "v -2 -1.5 1\nv 2 -1.5 1\nv 2 1.5 1\nv -2 1.5 1\n";
        const char* sides = "f 1 2 6 5\nf 2 3 7 6\nf 3 4 8 7\nf 4 1 5 8\nf 1 4 3 2\n";
        for (const QString& path : {closed, open}) {
            QFile f(path);
            QVERIFY(f.open(QIODevice::WriteOnly));
            f.write(vertices);
            f.write(sides);
            if (path == closed) f.write("f 5 6 7 8\n");  // the top, missing from the open one
        }
        doc = loadDefault();
        app::MainWindow w(doc.get(), nullptr, test::scratch("recovery-open-mesh"));
        w.show();
        QVERIFY(w.openScene(closed));
        QCOMPARE(doc->scene().object.unitScale, 0.01);
        QVERIFY2(w.files()->lastUnitGuess().contains("cm"), qPrintable(w.files()->lastUnitGuess()));
        QVERIFY2(w.files()->lastOpenWarnings().isEmpty(),
                 qPrintable(w.files()->lastOpenWarnings().join("; ")));
        QVERIFY(w.statusBar()->currentMessage().contains("cm"));
        QVERIFY(!w.findChild<QMessageBox*>("openWarnings"));
        const double lowest = (doc->worldFromObject() * Eigen::Vector3d(0, 0, -0.01)).z();
        QVERIFY2(std::abs(lowest) < 1e-12, qPrintable(QString::number(lowest)));
        QCOMPARE(doc->placedContacts(), 3);
        QVERIFY(doc->hasSolution());

        QVERIFY(w.openScene(open));
        const QString warnings = w.files()->lastOpenWarnings().join("; ");
        QVERIFY2(warnings.contains("open"), qPrintable(warnings));
        auto* box = w.findChild<QMessageBox*>("openWarnings");
        QVERIFY(box);
        QVERIFY2(box->informativeText().contains("open"), qPrintable(box->informativeText()));
        box->close();
        QCoreApplication::processEvents();

        // A scene whose contact is far from the surface is said so (scene::checkContacts).
        scene::Scene far = scene::loadScene(kScene);
        far.object.meshPath = scene::resolveMeshPath(far, kScene);
        far.contacts[0].position = Eigen::Vector3d(0.5, 0.5, 0.5);
        const QString farPath = test::scratch("far.trigrasp.json");
        scene::saveScene(far, farPath.toStdString());
        QVERIFY(w.openScene(farPath));
        const QString said = w.files()->lastOpenWarnings().join("; ");
        QVERIFY2(said.contains("finger 1 (contacts[0].position): expected a point on the surface"),
                 qPrintable(said));
        QVERIFY(w.findChild<QMessageBox*>("openWarnings"));
        w.undoStack()->setClean();
    }

    // Work undone back to the file leaves no recovery: a crash offered the
    // state the user had undone. A crashed session's recovery that was not
    // answered yet stays.
    void undoneWorkLeavesNoRecovery() {
        const QString folder = test::scratch("recovery-undone");
        {
            doc = loadDefault();
            app::MainWindow w(doc.get(), nullptr, folder);
            editMu(w, 0.65);
            w.autosave()->tick();
            QVERIFY(w.autosave()->hasRecovery());
            w.undoStack()->undo();
            QVERIFY(!w.files()->isModified());
            w.autosave()->tick();
            QVERIFY(!w.autosave()->hasRecovery());
            editMu(w, 0.7);
            w.autosave()->tick();
            QVERIFY(w.autosave()->hasRecovery());
        }  // a crash: no closeEvent, the recovery stays
        doc = loadDefault();
        app::MainWindow w(doc.get(), nullptr, folder);
        QVERIFY(w.autosave()->hasRecovery());
        w.autosave()->tick();  // unmodified, but the recovery is the crashed session's
        QVERIFY(w.autosave()->hasRecovery());
        w.autosave()->discard();
    }

    // A second window on the same recovery folder while the first runs: it
    // neither offers the first one's recovery as a crash's nor writes over
    // or removes it. Once the first is gone, its recovery is offered.
    void secondWindowLeavesTheFirstsRecovery() {
        const QString folder = test::scratch("recovery-shared");
        auto firstDoc = loadDefault();
        auto first = std::make_unique<app::MainWindow>(firstDoc.get(), nullptr, folder);
        QVERIFY(first->autosave()->ownsFolder());
        editMu(*first, 0.62);
        QString error;
        QVERIFY2(first->autosave()->writeNow(&error), qPrintable(error));
        {
            doc = loadDefault();
            app::MainWindow second(doc.get(), nullptr, folder);
            QVERIFY(!second.autosave()->ownsFolder());
            QVERIFY(!second.autosave()->hasRecovery());
            QVERIFY(!second.autosave()->writeNow(&error));
            QVERIFY2(error.contains(folder), qPrintable(error));
            second.autosave()->discard();
        }
        QVERIFY(first->autosave()->hasRecovery());
        first.reset();  // as after a crash: the recovery stays, the lock goes
        doc = loadDefault();
        app::MainWindow third(doc.get(), nullptr, folder);
        QVERIFY(third.autosave()->ownsFolder());
        QVERIFY(third.autosave()->hasRecovery());
        third.autosave()->discard();
    }

    // Saving puts the work in the file: the recovery of it is removed (it
    // stayed, and the next start offered saved work back as lost).
    void savingRemovesTheRecovery() {
        const QString scene = test::scratch("saved.trigrasp.json");
        doc = loadDefault();
        app::MainWindow w(doc.get(), nullptr, test::scratch("recovery-save"));
        QString error;
        QVERIFY2(w.files()->save(scene, &error),
                 qPrintable(error));  // a copy of the example, with its mesh path
        QCOMPARE(w.files()->currentPath(), scene);
        editMu(w, 0.66);
        QVERIFY2(w.autosave()->writeNow(&error), qPrintable(error));
        QVERIFY(w.autosave()->hasRecovery());
        QAction* save = nullptr;
        for (QAction* a : w.findChild<QMenu*>("fileMenu")->actions())
            if (a->shortcuts().contains(QKeySequence(QKeySequence::Save))) save = a;
        QVERIFY(save);
        save->trigger();
        QVERIFY(!w.files()->isModified());
        QVERIFY(!w.autosave()->hasRecovery());
        QCOMPARE(scene::loadScene(scene.toStdString()).friction.mu0, 0.66);
    }

    // Save As and Full Screen have keys on every desktop (Qt has none for
    // them on a plain X11 session), and the bundled examples are not saved
    // over.
    void shortcutsAndExamples() {
        app::MainWindow w(doc.get(), nullptr, test::scratch("recovery-keys"));
        QStringList keys;
        for (QAction* a : w.findChild<QMenu*>("fileMenu")->actions())
            if (!a->shortcut().isEmpty())
                keys << a->shortcut().toString(QKeySequence::PortableText);
        QVERIFY2(keys.contains(QKeySequence::keyBindings(QKeySequence::SaveAs)
                                   .value(0, QKeySequence("Ctrl+Shift+S"))
                                   .toString(QKeySequence::PortableText)),
                 qPrintable(keys.join(", ")));
        QVERIFY(app::isExampleScene(QString::fromLatin1(kScene)));
        QVERIFY(!app::isExampleScene(test::scratch("default.trigrasp.json")));
    }

    // Help > About says what the program is, its version and the paper.
    void helpMenuHasAbout() {
        app::MainWindow w(doc.get(), nullptr, test::scratch("recovery-help"));
        auto* help = w.findChild<QMenu*>("helpMenu");
        QVERIFY(help);
        QCOMPARE(help->actions().size(), 2);
        const QString about = app::MainWindow::aboutText();
        QVERIFY2(about.contains(QStringLiteral(TRIGRASP_TEST_VERSION)) && about.contains("Park") &&
                     about.contains("1990") && about.contains(QString::fromLatin1(qVersion())),
                 qPrintable(about));
    }

    // No solution, no forces to export: the CSV was three rows of zeros.
    void forcesExportNeedsASolution() {
        app::MainWindow w(doc.get(), nullptr, test::scratch("recovery-export"));
        auto* menu = w.findChild<QMenu*>("exportMenu");
        auto* forces = w.findChild<QAction*>("exportForces");
        QVERIFY(menu && forces);
        emit menu->aboutToShow();
        QVERIFY(forces->isEnabled());
        w.edits()->clearContacts();
        emit menu->aboutToShow();
        QVERIFY(!forces->isEnabled());
        w.undoStack()->undo();
        emit menu->aboutToShow();
        QVERIFY(forces->isEnabled());
        w.undoStack()->setClean();
    }

    // A scene's camera is the view the window opens with, and a save keeps
    // the view the user left; both were ignored (every scene framed the
    // object from the default angles, and saving wrote the camera it was
    // opened with).
    void sceneCameraIsOpenedAndSaved() {
        scene::Scene s = scene::loadScene(kScene);
        s.object.meshPath = scene::resolveMeshPath(s, kScene);
        s.camera.target = Eigen::Vector3d(0.1, 0, 0.02);
        s.camera.distance = 2;
        s.camera.yawDeg = 120;
        s.camera.pitchDeg = 70;
        const QString path = test::scratch("camera.trigrasp.json");
        scene::saveScene(s, path.toStdString());
        doc = loadDefault();
        app::MainWindow w(doc.get(), nullptr, test::scratch("recovery-camera"));
        QVERIFY(w.openScene(path));
        const widgets::Camera& c = w.viewport()->camera();
        QCOMPARE(c.yawDeg, 120.0f);
        QCOMPARE(c.pitchDeg, 70.0f);
        QCOMPARE(c.distance, 2.0f);
        QCOMPARE(c.target, QVector3D(0.1f, 0, 0.02f));
        w.viewport()->camera().orbit(15, -5);
        const widgets::Camera left = w.viewport()->camera();
        QString error;
        QVERIFY2(w.files()->save(path, &error), qPrintable(error));
        const scene::Scene saved = scene::loadScene(path.toStdString());
        QVERIFY(saved.camera.given);
        QCOMPARE(float(saved.camera.yawDeg), left.yawDeg);
        QCOMPARE(float(saved.camera.pitchDeg), left.pitchDeg);
        QCOMPARE(float(saved.camera.distance), left.distance);
        w.undoStack()->setClean();
    }
};

TRIGRASP_WINDOW_MAIN(WindowFiles)
#include "tst_window_files.moc"
