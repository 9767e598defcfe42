// Interaction tests on the real Viewport widget (under Xvfb): contacts placed
// by clicks, the object dragged with the mouse, and the solution shown
// checked against core/grasp for the same pose.
#include <QApplication>
#include <QMouseEvent>
#include <QSurfaceFormat>
#include <QtTest>

#include "../support/SendMouse.h"
#include "document/EditSink.h"
#include "document/GraspDocument.h"
#include "document/ViewportBinding.h"
#include "viewport/OffscreenView.h"
#include "viewport/Viewport.h"

using namespace trigrasp;
using test::sendMouse;

namespace {

QPointF project(const widgets::Viewport& v, const QVector3D& world) {
    const QMatrix4x4 vp =
        v.camera().projection(float(v.width()) / float(v.height())) * v.camera().view();
    const QVector3D ndc = vp.map(world);
    return {(ndc.x() + 1) * 0.5 * v.width(), (1 - ndc.y()) * 0.5 * v.height()};
}

}  // namespace

class ViewportTest : public QObject {
    Q_OBJECT
    widgets::GraspDocument doc;
    std::unique_ptr<widgets::Viewport> view;
    std::unique_ptr<widgets::DirectEdits> edits;  // the window's sink is its undo stack
    std::unique_ptr<widgets::ViewportBinding> binding;

private slots:
    void init() {
        QString error;
        QVERIFY2(
            doc.loadScene(
                QStringLiteral(TRIGRASP_SOURCE_DIR "/assets/scenes/default.trigrasp.json"), &error),
            qPrintable(error));
        view = std::make_unique<widgets::Viewport>();
        edits = std::make_unique<widgets::DirectEdits>(doc);
        binding = std::make_unique<widgets::ViewportBinding>(view.get(), &doc, edits.get());
        view->resize(800, 600);
        view->show();
        QVERIFY(QTest::qWaitForWindowExposed(view.get()));
        view->camera().setStandardView(widgets::Camera::View::Iso);
        view->frameAll();
    }
    void cleanup() {
        binding.reset();
        view.reset();
    }

    void placeThreeContactsByClicks() {
        doc.clearContacts();
        QCOMPARE(doc.placedContacts(), 0);
        QVERIFY(!doc.hasSolution());
        view->setMode(widgets::Viewport::Mode::PlaceContacts);
        // Aim at the visible side of the can, at mid height: three points
        // on its surface seen from the iso view (centre of mass height).
        const QVector3D centre = doc.viewState().objectCentre;
        const double r = 0.035;
        const double yaw = qDegreesToRadians(view->camera().yawDeg);
        const double angles[3] = {yaw - 0.6, yaw, yaw + 0.6};
        for (int i = 0; i < 3; ++i) {
            const QVector3D p(centre.x() + float(r * std::cos(angles[i])),
                              centre.y() + float(r * std::sin(angles[i])), centre.z());
            QTest::mouseClick(view.get(), Qt::LeftButton, Qt::NoModifier,
                              project(*view, p).toPoint());
            QCOMPARE(doc.placedContacts(), i + 1);
            const auto& c = doc.scene().contacts[i];
            // On the cylinder's side: radius 35 mm to within the tessellation
            // (the generator's 64-gon sags by r(1 - cos(pi/64)) = 0.04 mm).
            QVERIFY2(std::abs(std::hypot(c.position.x(), c.position.y()) - r) < 1e-4,
                     qPrintable(QString::number(std::hypot(c.position.x(), c.position.y()))));
            // Inward normal points toward the axis.
            QVERIFY(c.normalInward.head<2>().dot(c.position.head<2>()) < 0);
        }
        QVERIFY(doc.tracker() != nullptr);
    }

    void dragObjectUpdatesSolution() {
        QVERIFY(doc.hasSolution());
        const double k0 = doc.solution().k;
        const Eigen::Isometry3d before = doc.worldFromObject();
        view->setMode(widgets::Viewport::Mode::RotateObject);
        const QPointF a(400, 300), b(520, 240);
        sendMouse(view.get(), QEvent::MouseButtonPress, a, Qt::LeftButton);
        for (int i = 1; i <= 10; ++i)
            sendMouse(view.get(), QEvent::MouseMove, a + (b - a) * (i / 10.0), Qt::LeftButton);
        sendMouse(view.get(), QEvent::MouseButtonRelease, b, Qt::NoButton);
        QVERIFY(!doc.worldFromObject().isApprox(before, 1e-6));

        // The solution shown is exactly what core/grasp computes for this pose.
        grasp::ForceSolution expected;
        doc.tracker()->update(doc.tipsNow(), doc.requiredWrench(), expected);
        const auto& shown = doc.solution();
        QCOMPARE(shown.k, expected.k);
        for (int i = 0; i < 3; ++i) QVERIFY(shown.finalForce[i] == expected.finalForce[i]);
        QVERIFY2(std::abs(shown.k - k0) > 1e-6, "rotating the object must change k");
        // The view draws those forces.
        const auto& f = doc.viewState().fingers[0];
        QVERIFY(std::abs(f.final.x() - float(expected.finalForce[0].x())) < 1e-5f);
    }

    void dragFramesAtDragQualityStillFrameAntialiased() {
        // On llvmpipe (the test machine) a drag frame is single-sampled and
        // the frame after the release multisampled; on a GPU both are.
        const bool software =
            widgets::isSoftwareRenderer((view->makeCurrent(), widgets::currentRendererName()));
        view->doneCurrent();
        QVERIFY2(software, "the tests run under Mesa llvmpipe");
        view->setMode(widgets::Viewport::Mode::MoveObject);
        const QPointF a(400, 300), b(430, 310);
        sendMouse(view.get(), QEvent::MouseButtonPress, a, Qt::LeftButton);
        sendMouse(view.get(), QEvent::MouseMove, b, Qt::LeftButton);
        QVERIFY(view->interacting());
        view->grabFramebuffer();  // paints now
        QCOMPARE(view->lastFrameSamples(), widgets::dragSamples(software));
        QCOMPARE(view->lastFrameSamples(), 0);
        sendMouse(view.get(), QEvent::MouseButtonRelease, b, Qt::NoButton);
        QVERIFY(!view->interacting());
        const QImage still = view->grabFramebuffer();
        QCOMPARE(view->lastFrameSamples(), widgets::antialiasingSamples());
        QVERIFY(view->lastFrameSamples() > 0);
        QVERIFY(!still.isNull());
        // A wheel zoom is a short interaction that ends by itself.
        QWheelEvent wheel(QPointF(400, 300), view->mapToGlobal(QPointF(400, 300)), QPoint(),
                          QPoint(0, 120), Qt::NoButton, Qt::NoModifier, Qt::NoScrollPhase, false);
        QApplication::sendEvent(view.get(), &wheel);
        QVERIFY(view->interacting());
        QTRY_VERIFY_WITH_TIMEOUT(!view->interacting(), 2000);
        doc.resetPose();
    }

    void translateInViewPlane() {
        view->setMode(widgets::Viewport::Mode::MoveObject);
        const Eigen::Vector3d before = doc.worldFromObject().translation();
        const QPointF a(400, 300), b(460, 300);
        sendMouse(view.get(), QEvent::MouseButtonPress, a, Qt::LeftButton);
        sendMouse(view.get(), QEvent::MouseMove, b, Qt::LeftButton);
        sendMouse(view.get(), QEvent::MouseButtonRelease, b, Qt::NoButton);
        const Eigen::Vector3d moved = doc.worldFromObject().translation() - before;
        // Moving right on screen moves along the camera's right vector.
        const QVector3D right = view->camera().right().normalized();
        QVERIFY(moved.norm() > 0);
        QVERIFY(moved.normalized().dot(Eigen::Vector3d(right.x(), right.y(), right.z())) > 0.99);
        doc.resetPose();
        QVERIFY(doc.worldFromObject().isApprox(doc.scene().object.worldFromObject));
    }
};

int main(int argc, char** argv) {
    QSurfaceFormat::setDefaultFormat(widgets::defaultSurfaceFormat());
    QApplication app(argc, argv);
    ViewportTest t;
    return QTest::qExec(&t, argc, argv);
}

#include "tst_viewport.moc"
