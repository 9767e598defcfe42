// The scene's hand in the main window: the Joints dock lists its nine joints
// with the torques of the frame; a drag of the hand's base in Move Hand mode
// is one undoable command whose undo puts the base and the joints back; an
// edit of another kind leaves the hand's pose where it was; the panel marks
// a joint over its limit and a finger out of reach.
#include <QDockWidget>
#include <QLabel>
#include <QMouseEvent>
#include <QProgressBar>
#include <QTableWidget>
#include <QUndoStack>

#include "../support/SendMouse.h"
#include "../support/ShowAt.h"
#include "../support/WindowFixture.h"
#include "EditController.h"
#include "panels/JointsPanel.h"
#include "viewport/Viewport.h"

using namespace trigrasp;
using test::sendMouse;
using widgets::JointsPanel;

class WindowHand : public test::WindowSuite {
    Q_OBJECT

private slots:
    void jointsDockListsTheHandsJoints() {
        app::MainWindow w(doc.get(), nullptr, test::scratch("hand-joints"));
        w.show();
        QVERIFY(w.findChild<QDockWidget*>(QStringLiteral("jointsDock")));
        QTableWidget* t = w.joints()->table();
        QCOMPARE(t->rowCount(), 9);
        const widgets::HandTrack& h = *doc->hand();
        for (int q = 0; q < 9; ++q) {
            const hand::Joint& j = h.model().movingJoint(q);
            QCOMPARE(t->item(q, JointsPanel::Name)->text(), QString::fromStdString(j.name));
            QCOMPARE(t->item(q, JointsPanel::Finger)->text(), QString::number(j.finger + 1));
            // The torque shown is the frame's, to its three decimals.
            const QString tau = t->item(q, JointsPanel::Torque)->text().section(' ', 0, 0);
            QVERIFY(std::abs(QLocale().toDouble(tau) - h.frame().torque[q]) <= 5e-4);
            auto* load = qobject_cast<QProgressBar*>(t->cellWidget(q, JointsPanel::Load));
            QVERIFY(load);
            QCOMPARE(load->value(), int(std::lround(std::min(h.torqueRatio(q), 1.0) * 100)));
        }
        QVERIFY(w.joints()->statusText().startsWith(QStringLiteral("trihand")));
        QVERIFY(!w.joints()->statusText().contains(QStringLiteral("out of reach")));
    }

    void handDragIsOneUndoableCommand() {
        app::MainWindow w(doc.get(), nullptr, test::scratch("hand-undo"));
        QVERIFY(test::showAt(w, QSize(1200, 800)));
        const Eigen::Isometry3d start = doc->worldFromHand();
        const hand::JointVector q0 = doc->hand()->frame().q;
        widgets::Viewport* view = w.viewport();
        view->setMode(widgets::Viewport::Mode::MoveHand);
        const QPointF a(view->width() / 2.0, view->height() / 2.0);
        sendMouse(view, QEvent::MouseButtonPress, a, Qt::LeftButton);
        for (int i = 1; i <= 5; ++i)
            sendMouse(view, QEvent::MouseMove, a + QPointF(2 * i, -i), Qt::LeftButton);
        sendMouse(view, QEvent::MouseButtonRelease, a + QPointF(10, -5), Qt::NoButton);
        QCOMPARE(w.undoStack()->count(), 1);
        QCOMPARE(w.undoStack()->undoText(), QStringLiteral("Move hand"));
        const Eigen::Isometry3d moved = doc->worldFromHand();
        QVERIFY((moved.translation() - start.translation()).norm() > 1e-4);
        QVERIFY(doc->scene().hand->worldFromHand.isApprox(moved));
        // The object stayed; the fingers followed their contacts.
        QVERIFY(doc->worldFromObject().isApprox(doc->scene().object.worldFromObject));
        QVERIFY(!(doc->hand()->frame().q - q0).isZero(1e-9));
        for (int i = 0; i < 3; ++i) QVERIFY(doc->hand()->fingerReached(i));

        w.undoStack()->undo();
        QVERIFY(doc->worldFromHand().isApprox(start, 1e-15));
        for (int i = 0; i < 3; ++i) QVERIFY(doc->hand()->fingerReached(i));
        // Back at the base's start, IK finds the joints it had there (to its tolerance).
        QVERIFY((doc->hand()->frame().q - q0).norm() < 1e-6);
        w.undoStack()->redo();
        QVERIFY(doc->worldFromHand().isApprox(moved, 1e-15));

        // A turn is its own command; another edit keeps the hand where it is.
        w.edits()->rotateHand({0, 0, 1}, 0.05);
        w.edits()->dragFinished();
        QCOMPARE(w.undoStack()->undoText(), QStringLiteral("Turn hand"));
        const Eigen::Isometry3d turned = doc->worldFromHand();
        test::editMu(w, 0.7);
        QVERIFY(doc->worldFromHand().isApprox(turned, 1e-15));
        w.undoStack()->undo();  // mu0
        w.undoStack()->undo();  // the turn
        QVERIFY(doc->worldFromHand().isApprox(moved, 1e-15));
    }

    void panelMarksOverLimitAndOutOfReach() {
        app::MainWindow w(doc.get(), nullptr, test::scratch("hand-marks"));
        w.show();
        scene::Scene s = doc->scene();
        s.object.massKg = 8.0;  // pitch1 needs 3.9 N·m of its 2.5
        for (auto& f : s.fingers) f.maxForceNewton.reset();
        w.edits()->applyScene(s, [] { return QStringLiteral("heavy"); });
        QTableWidget* t = w.joints()->table();
        int shaded = 0;
        for (int q = 0; q < t->rowCount(); ++q) {
            const bool over = doc->hand()->overLimit(q);
            QCOMPARE(t->item(q, JointsPanel::Torque)->background().style() != Qt::NoBrush, over);
            shaded += over;
        }
        QVERIFY(shaded > 0);
        w.edits()->translate({0.10, 0, 0});
        w.edits()->dragFinished();
        QVERIFY(w.joints()->statusText().contains(QStringLiteral("out of reach")));
        for (int q = 0; q < t->rowCount(); ++q) {
            const int finger = doc->hand()->model().movingJoint(q).finger;
            QCOMPARE(t->item(q, JointsPanel::Finger)->background().style() != Qt::NoBrush,
                     !doc->hand()->fingerReached(finger) || doc->hand()->overLimit(q));
        }
    }
};

TRIGRASP_WINDOW_MAIN(WindowHand)
#include "tst_window_hand.moc"
