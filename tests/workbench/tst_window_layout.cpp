// The main window's layout: tool bar buttons that keep their places, a broken
// file that still opens the window, a legend that explains and collapses.
#include <QAbstractItemView>
#include <QAbstractSpinBox>
#include <QAction>
#include <QCheckBox>
#include <QComboBox>
#include <QDockWidget>
#include <QHeaderView>
#include <QLineEdit>
#include <QMap>
#include <QMenu>
#include <QMenuBar>
#include <QSettings>
#include <QStatusBar>
#include <QTemporaryDir>
#include <QToolBar>
#include <QToolButton>
#include <QUndoStack>
#include <QtTest>

#include "../support/ShowAt.h"
#include "EditController.h"
#include "MainWindow.h"
#include "document/GraspDocument.h"
#include "document/OverlayText.h"
#include "panels/ClassroomPanel.h"
#include "panels/ParametersPanel.h"

using namespace trigrasp;
using widgets::GraspDocument;

namespace {

const char* kScene = TRIGRASP_SOURCE_DIR "/assets/scenes/default.trigrasp.json";

std::unique_ptr<GraspDocument> loadDefault() {
    auto doc = std::make_unique<GraspDocument>();
    QString error;
    if (!doc->loadScene(kScene, &error)) qFatal("%s", qPrintable(error));
    return doc;
}

/// Where every tool bar button is, in window coordinates.
QList<QRect> buttonPlaces(const QMainWindow& w) {
    QList<QRect> out;
    for (const QToolBar* bar : w.findChildren<QToolBar*>())
        for (QAction* a : bar->actions())
            if (const QWidget* b = bar->widgetForAction(a))
                out << QRect(b->mapTo(&w, QPoint(0, 0)), b->size());
    return out;
}

/// Every widget's font; the size hints of the fields (Port, Baud, Rate in
/// the Hand dock: a hint that depends on the font, not on the layout's
/// widths); the headers' default section sizes (the rows' heights), by widget.
QMap<const QWidget*, QString> fontsAndSizes(const QWidget& w) {
    QMap<const QWidget*, QString> out;
    const auto all = w.findChildren<QWidget*>();
    for (const QWidget* c : all) {
        if (c->isWindow()) continue;  // menus, tooltips: their own windows
        QString line = QString("%1 %2 %3 font %4")
                           .arg(c->metaObject()->className(), c->objectName(),
                                c->parentWidget()->metaObject()->className())
                           .arg(c->font().toString());
        if (qobject_cast<const QLineEdit*>(c) || qobject_cast<const QComboBox*>(c) ||
            qobject_cast<const QAbstractSpinBox*>(c))
            line += QString(" hint %1x%2").arg(c->sizeHint().width()).arg(c->sizeHint().height());
        if (const auto* h = qobject_cast<const QHeaderView*>(c))
            line += " default section " + QString::number(h->defaultSectionSize());
        out.insert(c, line);
    }
    return out;
}

}  // namespace

class WindowLayout : public QObject {
    Q_OBJECT
    QTemporaryDir tmp_;

private slots:
    void initTestCase() {
        if (!app::MainWindow::platformCanShowWindow())
            QSKIP("the main window needs a display platform: run under xvfb-run");
        QStandardPaths::setTestModeEnabled(true);
        QCoreApplication::setOrganizationName("TriGraspTest");
        QVERIFY(tmp_.isValid());
    }

    // Undo and Redo carried the edit's name on the tool bar ("Undo Clear
    // contacts") and pushed Camera, Move, Rotate and Place aside by up to 190 px.
    void toolBarButtonsKeepTheirPlaces() {
        auto doc = loadDefault();
        app::MainWindow w(doc.get(), nullptr, tmp_.filePath("toolbar"));
        QVERIFY(test::showAt(w, QSize(1280, 800)));
        const QList<QRect> before = buttonPlaces(w);
        QVERIFY(before.size() >= 6);
        w.edits()->translate({0.01, 0, 0});
        w.edits()->dragFinished();
        w.edits()->clearContacts();
        w.undoStack()->undo();  // a redo to name as well
        QCoreApplication::processEvents();
        QCOMPARE(buttonPlaces(w), before);
        auto* undo = w.findChild<QAction*>("undoToolAction");
        auto* redo = w.findChild<QAction*>("redoToolAction");
        QVERIFY(undo && redo);
        QCOMPARE(undo->text(), QStringLiteral("Undo"));
        QCOMPARE(redo->text(), QStringLiteral("Redo"));
        QCOMPARE(undo->toolTip(), QStringLiteral("Undo Move object"));
        QCOMPARE(redo->toolTip(), QStringLiteral("Redo Clear contacts"));
        auto* edit = w.findChild<QMenu*>("editMenu");
        QVERIFY(edit);
        QCOMPARE(edit->actions().at(0)->text(), QStringLiteral("&Undo Move object"));
        QCOMPARE(edit->actions().at(1)->text(), QStringLiteral("&Redo Clear contacts"));
        w.undoStack()->setClean();
    }

    // The window says why a file named on the command line did not open.
    void openFailureIsShown() {
        GraspDocument doc;  // nothing loaded
        app::MainWindow w(&doc, nullptr, tmp_.filePath("failure"));
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        w.showOpenFailure("missing.obj",
                          "cannot open mesh 'missing.obj': No such file or directory");
        QVERIFY(w.statusBar()->currentMessage().contains("missing.obj could not be opened"));
        auto* box = w.findChild<QWidget*>("openFailed");
        QVERIFY(box);
        QTRY_VERIFY(box->isVisible());
    }

    // Turning projector mode off left giant, clipped fonts in the Results
    // table's headers, the Comparisons headers and the Hand dock's Port,
    // Baud and Rate fields, until a restart.
    void projectorModeRestoresEveryWidget() {
        auto doc = loadDefault();
        app::MainWindow w(doc.get(), nullptr, tmp_.filePath("projector"));
        QVERIFY(test::showAt(w, QSize(1280, 800)));
        QTest::qWait(50);
        const auto before = fontsAndSizes(w);
        w.classroom()->setProjectorMode(true);
        QTest::qWait(50);
        QVERIFY(fontsAndSizes(w) != before);  // the mode changes something
        w.classroom()->setProjectorMode(false);
        QTest::qWait(50);
        const auto after = fontsAndSizes(w);
        // Every widget that was there (the dock layout may add tab bars of its own).
        QStringList changed;
        for (auto it = before.begin(); it != before.end(); ++it)
            if (after.contains(it.key()) && after.value(it.key()) != it.value())
                changed << it.value() + "\n    now " + after.value(it.key());
        QVERIFY2(changed.isEmpty(),
                 qPrintable(QString::number(changed.size()) + " changed:\n" + changed.join('\n')));
        QSettings().remove("prefs/projectorMode");
    }

    // The classroom's step is shown in the view from the start: step 1 was
    // selected, but every force was drawn until a step was clicked.
    void classroomHighlightAtStart() {
        auto doc = loadDefault();
        app::MainWindow w(doc.get(), nullptr, tmp_.filePath("highlight"));
        w.setClassroomMode(true);
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        const auto& step = w.classroom()->steps().at(std::size_t(w.classroom()->currentStep()));
        const widgets::ViewOptions& shown = doc->viewState().options;
        QTRY_COMPARE(shown.manipulationForces, step.highlight.manipulationForces);
        QCOMPARE(shown.internalForces, step.highlight.internalForces);
        QCOMPARE(shown.finalForces, step.highlight.finalForces);
        QCOMPARE(shown.cones, step.highlight.cones);
        QCOMPARE(shown.basis, step.highlight.basis);
        // Step 1 is about the grasp cones: not every force is drawn.
        QVERIFY(!(shown.manipulationForces && shown.internalForces && shown.finalForces));
    }

    // The legend covered a third of the view and left a newcomer guessing
    // which end of an arrow is the contact, which way a cone opens and what
    // the teal triangle is. It says so, and View > Legend Explanations (L)
    // collapses it to its first line and opens it again.
    void legendExplainsAndCollapses() {
        auto doc = loadDefault();
        app::MainWindow w(doc.get(), nullptr, tmp_.filePath("legend"));
        QVERIFY(test::showAt(w, QSize(1280, 800)));
        QVERIFY(doc->solution().feasible);
        const auto texts = [&] {
            QStringList out;
            for (const auto& line : widgets::OverlayText::of(*doc).legend) out << line.text;
            return out;
        };
        const QStringList open = texts();
        QVERIFY2(open.filter("arrows end at the contact").size() == 1, qPrintable(open.join('|')));
        QVERIFY2(open.filter("cones open outward").size() == 1, qPrintable(open.join('|')));
        QVERIFY2(open.filter("teal triangle: internal-force basis").size() == 1,
                 qPrintable(open.join('|')));
        QVERIFY(open.first().startsWith("k = ") && open.first().contains("critical finger"));
        const int openHeight = doc->viewState().legend.image.height();
        auto* action = w.findChild<QAction*>("legendAction");
        QVERIFY(action && action->isCheckable() && action->isChecked());
        QCOMPARE(action->shortcut(), QKeySequence(Qt::Key_L));
        action->trigger();
        QVERIFY(!doc->viewState().options.legendDetails);
        QCOMPARE(texts(), QStringList{open.first()});
        QVERIFY2(doc->viewState().legend.image.height() * 3 < openHeight,
                 qPrintable(QString("collapsed %1 px, open %2 px")
                                .arg(doc->viewState().legend.image.height())
                                .arg(openHeight)));
        QVERIFY(!w.parameters()->toggle("legendDetails")->isChecked());
        w.parameters()->toggle("legendDetails")->setChecked(true);  // and back from the panel
        QVERIFY(action->isChecked());
        QCOMPARE(texts(), open);
        QCOMPARE(doc->viewState().legend.image.height(), openHeight);
    }
};

QTEST_MAIN(WindowLayout)
#include "tst_window_layout.moc"
