// Edit > Find Grasps in the main window: the search lists the best K with
// the measures of each (the values the core gives for those contacts), a
// row under the mouse shows its contacts in the view, a click applies them
// as one edit that undo takes back and redo puts again; Cancel stops a
// search under way.
#include <QAction>
#include <QComboBox>
#include <QProgressBar>
#include <QPushButton>
#include <QSignalSpy>
#include <QSpinBox>
#include <QTableWidget>
#include <QUndoStack>

#include "../support/WindowFixture.h"
#include "QualityTools.h"
#include "qualityview/FindGraspsDialog.h"
#include "qualityview/MeasureText.h"

using namespace trigrasp;
using widgets::FindGraspsDialog;

class WindowFindGrasps : public QObject {
    Q_OBJECT

private slots:
    void initTestCase() { TRIGRASP_WINDOW_SUITE("TriGraspTest"); }

    void applyIsUndoable() {
        auto doc = test::loadDefault();
        app::MainWindow w(doc.get(), nullptr, test::scratch("find-apply"));
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        w.qualityTools()->findGraspsAction()->trigger();
        FindGraspsDialog& d = *w.qualityTools()->findGraspsDialog();
        QVERIFY(QTest::qWaitForWindowExposed(&d));
        d.samplesBox()->setValue(60);
        d.topBox()->setValue(3);
        d.measureBox()->setCurrentIndex(d.measureBox()->findData(int(quality::Measure::EpsilonL1)));
        QSignalSpy finished(&d, &FindGraspsDialog::searchFinished);
        QTest::mouseClick(d.searchButton(), Qt::LeftButton);
        QVERIFY(finished.wait(60000));
        QVERIFY(!d.lastCancelled());
        const auto grasps = d.grasps();
        QVERIFY2(grasps.size() >= 2, qPrintable(d.statusText()));
        QVERIFY(grasps.size() <= 3);
        QCOMPARE(d.table()->rowCount(), int(grasps.size()));
        quality::WrenchSpace space;
        for (int r = 0; r < int(grasps.size()); ++r) {
            // The numbers listed are the grasp's own, best first.
            const quality::WrenchQuality q = space.evaluate(grasps[std::size_t(r)].grasp);
            QCOMPARE(d.table()->item(r, 0)->text(), widgets::formatMeasure(q.epsilonL1));
            QCOMPARE(d.table()->item(r, 2)->text(), widgets::formatMeasure(q.epsilonLinf));
            if (r > 0) QVERIFY(*grasps[std::size_t(r)].score <= *grasps[std::size_t(r - 1)].score);
        }
        // Hover: the row's contacts drawn in the view; nothing applied.
        const test::Fingerprint before = test::print(*doc);
        const int commands = w.undoStack()->count();
        emit d.table()->cellEntered(1, 0);
        const widgets::GraspPreviewItem& p = doc->viewState().preview;
        QVERIFY(p.shown);
        for (int i = 0; i < 3; ++i)
            QCOMPARE(p.position[i], QVector3D(grasps[1].grasp.contacts[i].position.x(),
                                              grasps[1].grasp.contacts[i].position.y(),
                                              grasps[1].grasp.contacts[i].position.z()));
        QCOMPARE(w.undoStack()->count(), commands);
        // Click: applied, one command.
        const QRect cell = d.table()->visualItemRect(d.table()->item(1, 0));
        QTest::mouseClick(d.table()->viewport(), Qt::LeftButton, {}, cell.center());
        QCOMPARE(w.undoStack()->count(), commands + 1);
        QVERIFY(!doc->viewState().preview.shown);
        for (int i = 0; i < 3; ++i)
            QCOMPARE(doc->scene().contacts[i].position, grasps[1].grasp.contacts[i].position);
        QCOMPARE(doc->placedContacts(), 3);
        w.undoStack()->undo();
        QVERIFY(test::print(*doc) == before);
        w.undoStack()->redo();
        for (int i = 0; i < 3; ++i)
            QCOMPARE(doc->scene().contacts[i].position, grasps[1].grasp.contacts[i].position);
    }

    void cancelStopsTheSearch() {
        auto doc = test::loadDefault();
        app::MainWindow w(doc.get(), nullptr, test::scratch("find-cancel"));
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        FindGraspsDialog& d = *w.qualityTools()->findGraspsDialog();
        d.show();
        // 400 samples: 1.1e7 triples, minutes at today's speed; Cancel is
        // looked at between pairs of the triple loop.
        d.samplesBox()->setValue(400);
        QSignalSpy finished(&d, &FindGraspsDialog::searchFinished);
        QTest::mouseClick(d.searchButton(), Qt::LeftButton);
        QVERIFY(d.running());
        QVERIFY(!d.searchButton()->isEnabled());
        QVERIFY(d.cancelButton()->isEnabled());
        QCOMPARE(finished.count(), 0);  // still under way
        QTest::mouseClick(d.cancelButton(), Qt::LeftButton);
        QVERIFY(finished.wait(30000));
        QVERIFY(d.lastCancelled());
        QVERIFY(!d.running());
        QVERIFY(d.grasps().empty());
        QCOMPARE(d.table()->rowCount(), 0);
        QVERIFY(d.progressBar()->value() < 1000);
        QVERIFY(d.searchButton()->isEnabled());
        QCOMPARE(d.statusText(), FindGraspsDialog::tr("Cancelled."));
    }
};

TRIGRASP_WINDOW_MAIN(WindowFindGrasps)
#include "tst_window_find_grasps.moc"
