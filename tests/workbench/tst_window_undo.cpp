// The main window's undo stack: undo and redo restore the solution exactly,
// an edit the document refuses is undone and said, clicks place contacts
// in order, an undo is one point on the plots.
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

#include "../support/ShowAt.h"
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
using test::print;
using widgets::GraspDocument;

class WindowUndo : public test::WindowSuite {
    Q_OBJECT

private slots:
    void undoRedoRestoreExactly() {
        app::MainWindow w(doc.get(), nullptr, test::scratch("undo"));
        w.show();
        const Fingerprint start = print(*doc);
        // One drag: three moves merged into one command.
        w.edits()->translate({0.01, 0, 0});
        w.edits()->translate({0, 0.01, 0});
        w.edits()->rotate({0, 0, 1}, 0.4);
        w.edits()->dragFinished();
        QCOMPARE(w.undoStack()->count(), 1);
        const Fingerprint dragged = print(*doc);
        QVERIFY(!(dragged == start));
        editMu(w, 0.55);
        QCOMPARE(doc->scene().friction.mu0, 0.55);
        const Fingerprint edited = print(*doc);
        w.edits()->clearContacts();
        QVERIFY(!doc->hasSolution());
        QCOMPARE(w.undoStack()->count(), 3);

        w.undoStack()->undo();
        QVERIFY(print(*doc) == edited);
        w.undoStack()->undo();
        QVERIFY(print(*doc) == dragged);
        QCOMPARE(w.parameters()->field("mu0")->value().value_or(0), start.mu0);
        w.undoStack()->undo();
        QVERIFY(print(*doc) == start);
        w.undoStack()->redo();
        w.undoStack()->redo();
        QVERIFY(print(*doc) == edited);
        w.undoStack()->redo();
        QCOMPARE(doc->placedContacts(), 0);
        w.undoStack()->setClean();
    }

    // The status line keeps the solution when a menu's status tip passes
    // over it (it was cleared until the next solve).
    // An edit the document refuses (it throws) is undone, not recorded, and
    // said in the status bar; an exception out of the edit's slot ended the
    // program.
    void refusedEditIsUndoneAndSaid() {
        app::MainWindow w(doc.get(), nullptr, test::scratch("recovery-refused"));
        w.show();
        w.edits()->translate({0.01, 0, 0});
        w.edits()->dragFinished();
        const Fingerprint before = print(*doc);
        const int count = w.undoStack()->count();
        QString said;
        connect(w.edits(), &app::EditController::editRefused, this,
                [&](const QString& r) { said = r; });
        w.edits()->record([] { return QStringLiteral("Shorten finger 1"); },
                          [&] {
                              doc->translate({0, 0.02, 0});  // a first part that did go through
                              scene::Scene s = doc->scene();
                              s.fingers[0].capsuleLength = s.fingers[0].capsuleRadius;
                              doc->setScene(s);
                          });
        QCOMPARE(w.undoStack()->count(), count);
        QVERIFY(print(*doc) == before);
        QVERIFY2(said.startsWith(QStringLiteral("Shorten finger 1 was not applied: ")) &&
                     said.contains("capsule"),
                 qPrintable(said));
        QCOMPARE(w.statusBar()->currentMessage(), said);
        w.undoStack()->setClean();
    }

    // After Clear Contacts the clicks place contacts 1, 2, 3 in order and the
    // grasp needs all three: the first click placed contact 2, and the grasp
    // was completed with the cleared contact 1.
    void clicksAfterAClearPlaceOneTwoThree() {
        app::MainWindow w(doc.get(), nullptr, test::scratch("recovery-clicks"));
        w.show();
        const Eigen::Vector3d centre = doc->worldFromObject() * doc->centreOfMassObject();
        // Three rays at the can's side from 120 degrees apart, and one more.
        const auto click = [&](double deg) {
            const double a = deg * M_PI / 180;
            const Eigen::Vector3d from =
                centre + 0.5 * Eigen::Vector3d(std::cos(a), std::sin(a), 0);
            const Eigen::Vector3d dir = centre - from;
            emit w.viewport()->surfaceClicked(QVector3D(from.x(), from.y(), from.z()),
                                              QVector3D(dir.x(), dir.y(), dir.z()));
        };
        click(10);  // replaces contact 1 of the complete grasp
        w.edits()->clearContacts();
        QCOMPARE(doc->placedContacts(), 0);
        click(100);
        QCOMPARE(doc->placedContacts(), 1);
        click(220);
        QCOMPARE(doc->placedContacts(), 2);
        QVERIFY(!doc->hasSolution());
        click(340);
        QCOMPARE(doc->placedContacts(), 3);
        QVERIFY(doc->hasSolution());
        const auto degrees = [&](int j) {  // where contact j is around the centre, in the world
            const Eigen::Vector3d p =
                doc->worldFromObject() * doc->scene().contacts[j].position - centre;
            return std::atan2(p.y(), p.x()) * 180 / M_PI;
        };
        for (int j = 0; j < 3; ++j) {
            const double deg = degrees(j);
            const double want = std::remainder(100.0 + 120 * j, 360.0);
            QVERIFY2(std::abs(std::remainder(deg - want, 360.0)) < 1,
                     qPrintable(QString("contact %1 at %2 degrees").arg(j + 1).arg(deg)));
        }
        click(40);  // a complete grasp: clicks replace 1, 2, 3 in turn
        const double first = degrees(0);
        QVERIFY2(std::abs(first - 40) < 1, qPrintable(QString::number(first)));
        w.undoStack()->setClean();
    }

    void statusLineSurvivesStatusTips() {
        app::MainWindow w(doc.get(), nullptr, test::scratch("recovery-status"));
        w.show();
        auto* line = w.findChild<QLabel*>("statusSolution");
        QVERIFY(line);
        const QString before = line->text();
        QVERIFY2(before.startsWith("k = "), qPrintable(before));
        QStatusTipEvent tip(QStringLiteral("Opens a file"));
        QCoreApplication::sendEvent(&w, &tip);
        QStatusTipEvent gone{QString()};
        QCoreApplication::sendEvent(&w, &gone);
        QCOMPARE(line->text(), before);
        QVERIFY(line->isVisible());
    }

    // An undo or redo is one state: one solve, one point on the plots, with
    // the restored k. It gave two, the first at the scene's starting pose,
    // which the grasp never had at that time.
    void undoIsOnePointOnThePlots() {
        app::MainWindow w(doc.get(), nullptr, test::scratch("undo-plot"));
        w.edits()->rotate({0, 1, 0}, 0.2);
        const double kRotated = doc->solution().k;
        editMu(w, 0.7);
        const double kEdited = doc->solution().k;
        QVERIFY(std::abs(kEdited - kRotated) > 1e-6);
        int solves = 0;
        connect(doc.get(), &GraspDocument::solutionChanged, this, [&] { ++solves; });
        const std::size_t before = w.history()->samples().size();
        w.undoStack()->undo();
        QCOMPARE(solves, 1);
        QCOMPARE(w.history()->samples().size(), before + 1);
        QCOMPARE(w.history()->samples().back().k, kRotated);
        QCOMPARE(doc->solution().k, kRotated);
        w.undoStack()->redo();
        QCOMPARE(solves, 2);
        QCOMPARE(w.history()->samples().back().k, kEdited);
        w.undoStack()->setClean();
    }

    // In the window's Results dock too, a long reason gets all its lines.
    void longReasonIsShownWholeInTheDock() {
        QSettings().clear();
        doc = test::loadDefault();
        app::MainWindow w(doc.get(), nullptr, test::scratch("long-reason"));
        QVERIFY(test::showAt(w, QSize(1280, 800)));
        scene::Scene sc = doc->scene();
        sc.fingers[0].maxForceNewton = 0.5;
        doc->setScene(sc);
        QVERIFY(!doc->solution().feasible);
        auto* label = w.results()->findChild<QLabel*>("feasible");
        QVERIFY(label);
        QTRY_VERIFY2(label->height() >= label->heightForWidth(label->width()),
                     qPrintable(QString("%1 px for %2 (%3)")
                                    .arg(label->height())
                                    .arg(label->heightForWidth(label->width()))
                                    .arg(label->text())));
        w.undoStack()->setClean();
    }

    // Ctrl+Z right after Enter in a field undoes that edit (the field kept the
    // keys and undid nothing); while a number is being typed it undoes the
    // typing.
    void undoKeysFromAField() {
        app::MainWindow w(doc.get(), nullptr, test::scratch("undo-keys"));
        w.show();
        w.activateWindow();
        QVERIFY(QTest::qWaitForWindowActive(&w));
        const double mu = doc->scene().friction.mu0;
        QLineEdit* e = w.parameters()->field("mu0")->editor();
        e->setFocus();
        e->selectAll();
        QTest::keyClicks(e, QLocale().toString(0.65, 'f', 2));
        QTest::keyClick(e, Qt::Key_Return);
        QCOMPARE(doc->scene().friction.mu0, 0.65);
        QVERIFY(e->hasFocus());
        QTest::keyClick(e, Qt::Key_Z, Qt::ControlModifier);
        QCOMPARE(doc->scene().friction.mu0, mu);
        QCOMPARE(e->text(), QLocale().toString(mu, 'f', 3));
        QTest::keyClick(e, Qt::Key_Z, Qt::ControlModifier | Qt::ShiftModifier);
        QCOMPARE(doc->scene().friction.mu0, 0.65);
        // typing: the keys are the field's
        QTest::keyClick(e, Qt::Key_End);
        QTest::keyClick(e, Qt::Key_5);
        const QString typed = e->text();
        QTest::keyClick(e, Qt::Key_Z, Qt::ControlModifier);
        QVERIFY(e->text() != typed);
        QCOMPARE(doc->scene().friction.mu0, 0.65);
        w.undoStack()->setClean();
    }
};

TRIGRASP_WINDOW_MAIN(WindowUndo)
#include "tst_window_undo.moc"
