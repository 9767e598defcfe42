// The main window in the classroom: the step-through and the plots follow
// the drag, leaving it restores the view, projector mode fits a small
// projector and gives the layout back.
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
using test::loadDefault;

class WindowClassroom : public test::WindowSuite {
    Q_OBJECT

private slots:
    void classroomAndPlotsFollowTheDrag() {
        app::MainWindow w(doc.get(), nullptr, test::scratch("plots"));
        w.setClassroomMode(true);
        w.show();
        const int before = w.plots()->pointCount();
        for (int i = 0; i < 5; ++i) w.edits()->rotate({0, 1, 0}, 0.05);
        QCOMPARE(w.plots()->pointCount(), before + 5);
        QCOMPARE(w.classroom()->stepCount(), 8);  // the seven of the pipeline, the hand's torques
        QString error;
        QVERIFY2(w.plots()->exportCsv(test::scratch("history.csv"), &error), qPrintable(error));
        QVERIFY2(w.plots()->exportPng(test::scratch("plots.png"), &error), qPrintable(error));
        QCOMPARE(QImage(test::scratch("plots.png")).isNull(), false);
        w.undoStack()->setClean();
    }

    // The steps' highlights are the classroom's: leaving it (the Plots tab,
    // or closing its dock) gives the view its own options back. Cones and
    // forces stayed hidden after step 1.
    void leavingTheClassroomRestoresTheView() {
        widgets::ViewOptions own = doc->viewState().options;
        own.internalForces = false;  // one of the user's own choices, which must come back too
        doc->setViewOptions(own);
        app::MainWindow w(doc.get(), nullptr, test::scratch("recovery-highlight"));
        w.setClassroomMode(true);
        w.show();
        QCoreApplication::processEvents();
        const auto flags = [](const widgets::ViewOptions& o) {
            return QVector<bool>{o.cones, o.manipulationForces, o.internalForces, o.finalForces,
                                 o.basis, o.screwAxis};
        };
        const QVector<bool> before = flags(own);
        bool changed = false;
        for (int step = 0; step < w.classroom()->stepCount(); ++step) {
            w.classroom()->setCurrentStep(step);
            changed |= flags(doc->viewState().options) != before;
        }
        w.classroom()->setCurrentStep(0);
        QVERIFY2(changed, "no step changed the view: nothing to restore");
        QVERIFY(flags(doc->viewState().options) != before);
        w.findChild<QDockWidget*>("plotsDock")->raise();
        QCoreApplication::processEvents();
        QCOMPARE(flags(doc->viewState().options), before);
        QCOMPARE(w.findChild<QCheckBox*>("cones")->isChecked(), before[0]);
        // Back in the classroom, its step's view again.
        const QVector<bool> stepView = [&] {
            w.classroom()->setCurrentStep(0);
            return flags(doc->viewState().options);
        }();
        w.findChild<QDockWidget*>("plotsDock")->raise();
        QCoreApplication::processEvents();
        w.findChild<QDockWidget*>("classroomDock")->raise();
        QCoreApplication::processEvents();
        QCOMPARE(flags(doc->viewState().options), stepView);
        w.undoStack()->setClean();
    }

    void projectorModeFitsASmallProjector() {
        // In the large font the work docks made the window 1423x977; the
        // mode puts them aside, fits 1024x768, and brings them back after.
        QSettings().clear();
        doc = loadDefault();
        app::MainWindow w(doc.get(), nullptr, test::scratch("projector"));
        w.setClassroomMode(true);
        QVERIFY(test::showAt(w, QSize(1024, 768)));
        QVERIFY(w.parameters()->isVisible());
        w.classroom()->setCurrentStep(0);  // the legend of the step projector mode shows
        QCoreApplication::processEvents();
        // Measured in a view wide enough for every line unwrapped, so that
        // only the text size differs (the view's own width changes with the
        // docks, and a narrow one wraps the lines).
        const QSize measure(4000, 768);
        const QSize shown = w.viewport()->size();
        doc->setViewSize(measure);
        const int legend = doc->viewState().legend.image.height();
        QVERIFY(legend > 0);
        w.classroom()->setProjectorMode(true);
        QCoreApplication::processEvents();
        doc->setViewSize(measure);
        // the view's legend is read from the back of the room too
        QVERIFY2(doc->viewState().legend.image.height() >= 2 * legend - 4,
                 qPrintable(QStringLiteral("%1 -> %2")
                                .arg(legend)
                                .arg(doc->viewState().legend.image.height())));
        doc->setViewSize(shown);
        QVERIFY(!w.parameters()->isVisible());
        QVERIFY(!w.results()->isVisible());
        QVERIFY(w.classroom()->isVisible());
        const QSize least = w.minimumSizeHint().expandedTo(w.minimumSize());
        QVERIFY2(least.width() <= 1024 && least.height() <= 768,
                 qPrintable(QStringLiteral("%1x%2").arg(least.width()).arg(least.height())));
        w.classroom()->setProjectorMode(false);
        QCoreApplication::processEvents();
        doc->setViewSize(measure);
        QCOMPARE(doc->viewState().legend.image.height(), legend);
        doc->setViewSize(shown);
        QVERIFY(w.parameters()->isVisible());
        QVERIFY(w.results()->isVisible());
        QSettings().clear();
        w.undoStack()->setClean();
    }

    // Projector mode on and off again gives the window back as it was: the
    // docks' widths, the view, the results' captions (they stayed cut to
    // "Mar / forc" with the parameters dock 480 px wide).
    void projectorModeOffRestoresTheLayout() {
        QSettings().clear();
        doc = loadDefault();
        app::MainWindow w(doc.get(), nullptr, test::scratch("projector-off"));
        w.setClassroomMode(true);
        QVERIFY(test::showAt(w, QSize(1280, 800)));
        QTest::qWait(100);
        auto layout = [&] {
            QHeaderView* h = w.results()->table()->verticalHeader();
            return QStringList{
                QString("parameters %1").arg(w.parameters()->width()),
                QString("results %1").arg(w.results()->width()),
                QString("view %1x%2").arg(w.viewport()->width()).arg(w.viewport()->height()),
                QString("captions %1 of %2").arg(h->width()).arg(h->sizeHint().width()),
                QString("row0 %1").arg(w.results()->table()->rowHeight(0)),
                QString("classroom split %1").arg([&] {
                    QStringList sizes;
                    for (const QSplitter* sp : w.classroom()->findChildren<QSplitter*>())
                        for (int v : sp->sizes()) sizes << QString::number(v);
                    return sizes.join(' ');
                }())};
        };
        const QStringList before = layout();
        w.classroom()->setProjectorMode(true);
        QTest::qWait(100);
        w.classroom()->setProjectorMode(false);
        QTest::qWait(100);
        QCOMPARE(layout(), before);
        QSettings().clear();
        w.undoStack()->setClean();
    }

    // Projector mode shows what the highlighted step is about from the start:
    // step 1 (the basis) without the force arrows; it showed every force
    // until Next and Previous were pressed.
    void projectorModeShowsTheStepsView() {
        QSettings().clear();
        doc = loadDefault();
        app::MainWindow w(doc.get(), nullptr, test::scratch("projector-step"));
        w.show();
        QVERIFY(doc->viewState().options.finalForces &&
                doc->viewState().options.manipulationForces);
        w.classroom()->setProjectorMode(true);
        QCoreApplication::processEvents();
        QCOMPARE(w.classroom()->currentStep(), 0);
        QVERIFY(doc->viewState().options.basis);
        QVERIFY(!doc->viewState().options.finalForces &&
                !doc->viewState().options.manipulationForces);
        w.classroom()->setProjectorMode(false);
        QSettings().clear();
        w.undoStack()->setClean();
    }

    void firstStartGivesTheViewTheRoom() {
        // No saved layout: the 3D view gets over half the height (the plots
        // took half the window before), the finger columns of the results
        // table fit their numbers, and the parameters form needs no
        // sideways scrolling.
        QSettings().clear();
        doc = loadDefault();
        app::MainWindow w(doc.get(), nullptr, test::scratch("layout"));
        w.setClassroomMode(true);  // the classroom's step list is the widest bottom dock
        QVERIFY(test::showAt(w, QSize(1280, 800)));
        QTest::qWait(50);
        const double share = double(w.viewport()->height()) / w.height();
        QVERIFY2(share > 0.5, qPrintable(QString::number(share)));
        QTableWidget* table = w.results()->table();
        const int number = table->fontMetrics().horizontalAdvance(QStringLiteral("(-00.000;"));
        for (int c = 0; c < 3; ++c)
            QVERIFY2(table->columnWidth(c) >= number,
                     qPrintable(QString::number(table->columnWidth(c))));
        auto* scroll = w.parameters()->findChild<QScrollArea*>();
        QVERIFY(scroll);
        QVERIFY2(scroll->widget()->width() >= scroll->widget()->minimumSizeHint().width(),
                 qPrintable(QString::number(scroll->widget()->width())));
        w.undoStack()->setClean();
    }
};

TRIGRASP_WINDOW_MAIN(WindowClassroom)
#include "tst_window_classroom.moc"
