// Baseline-image tests of the offscreen renderer (run under Xvfb).
#include <QGuiApplication>
#include <QSurfaceFormat>
#include <QtTest>

#include "../support/AllocationCounter.h"
#include "../support/ImageCompare.h"
#include "document/GraspDocument.h"
#include "viewport/OffscreenView.h"

using namespace trigrasp;

class RenderTest : public QObject {
    Q_OBJECT
private:
    /// DOC from its scene's camera, framed on the object (or, with FRAMEHAND,
    /// on the middle of the object and the hand above it).
    QImage render(widgets::GraspDocument& doc, QSize size = QSize(640, 480),
                  bool frameHand = false) {
        widgets::OffscreenView view;
        QString error;
        if (!view.create(size, &error)) {
            qWarning("%s", qPrintable(error));
            return {};
        }
        doc.setViewSize(size);
        widgets::Camera camera;
        camera.yawDeg = float(doc.scene().camera.yawDeg);
        camera.pitchDeg = float(doc.scene().camera.pitchDeg);
        if (frameHand) {
            const Eigen::Vector3d base = doc.worldFromHand().translation();
            const QVector3D mid =
                0.5f * (doc.viewState().objectCentre +
                        QVector3D(float(base.x()), float(base.y()), float(base.z())));
            camera.frame(mid, doc.viewState().objectRadius * 2.4f);
        } else {
            camera.frame(doc.viewState().objectCentre, doc.viewState().objectRadius * 1.3f);
        }
        return view.render(doc.viewState(), camera);
    }
    /// The object and the hand above it: the view framed on the middle of both.
    QImage renderWithHand(widgets::GraspDocument& doc) {
        return render(doc, QSize(640, 480), true);
    }
    /// The pictures of the grasp's display are taken without the scene's
    /// hand (its links would hide the cones and arrows they are about); the
    /// hand has pictures of its own (hand-default, hand-limits).
    bool load(widgets::GraspDocument& doc, const char* scene, bool withHand = false) {
        QString error;
        const bool ok =
            doc.loadScene(QStringLiteral(TRIGRASP_SOURCE_DIR "/assets/scenes/") + scene, &error);
        if (!ok) qWarning("%s", qPrintable(error));
        if (ok && !withHand) {
            scene::Scene s = doc.scene();
            s.hand.reset();
            doc.setScene(s);
        }
        return ok;
    }

    /// IMG, a picture, against the baseline NAME.
    static void compareToBaseline(const QImage& img, const char* name) {
        QVERIFY(!img.isNull());
        const QString failure = test::checkBaseline(img, name);
        QVERIFY2(failure.isEmpty(), qPrintable(failure));
    }

    static widgets::ViewOptions only(bool widgets::ViewOptions::*field) {
        widgets::ViewOptions o;
        o.cones = o.basis = o.screwAxis = o.fingers = false;
        o.manipulationForces = o.internalForces = o.finalForces = false;
        if (field) o.*field = true;
        return o;
    }
    void overlayBaseline(bool widgets::ViewOptions::*field, const char* name, bool rotate) {
        widgets::GraspDocument doc;
        QVERIFY(load(doc, "default.trigrasp.json"));
        if (rotate) {
            doc.translate(Eigen::Vector3d(0, 0, 0.05));
            doc.rotateAboutCentre(Eigen::Vector3d(1, 1, 0).normalized(), 0.5);
        }
        doc.setViewOptions(only(field));
        compareToBaseline(render(doc), name);
    }

private slots:
    void comparatorDetectsChange() {
        // The comparison itself must be able to fail: a changed square is caught.
        QImage a(100, 100, QImage::Format_RGB32);
        a.fill(Qt::white);
        QImage b = a;
        for (int y = 0; y < 10; ++y)
            for (int x = 0; x < 10; ++x) b.setPixel(x, y, qRgb(0, 0, 0));
        const auto d = test::compareImages(b, a, test::kChannelThreshold);
        QVERIFY(d.differingFraction > test::kMaxDifferingFraction);
        QCOMPARE(test::compareImages(a, a, 0).differingFraction, 0.0);
    }

    void defaultScene() {
        widgets::GraspDocument doc;
        QVERIFY(load(doc, "default.trigrasp.json"));
        compareToBaseline(render(doc), "default");
    }

    void handHoldsTheDefaultCan() {
        widgets::GraspDocument doc;
        QVERIFY(load(doc, "default.trigrasp.json", true));
        QVERIFY(doc.hand());
        for (int i = 0; i < 3; ++i) QVERIFY(doc.hand()->fingerReached(i));
        compareToBaseline(renderWithHand(doc), "hand-default");
    }

    void handWithAFingerOutOfReachAndAJointOverItsLimit() {
        widgets::GraspDocument doc;
        QVERIFY(load(doc, "default.trigrasp.json", true));
        // 8 kg, no force limits: the first pitch joints need about 3.9 N·m of their 2.5.
        scene::Scene s = doc.scene();
        s.object.massKg = 8.0;
        for (auto& f : s.fingers) f.maxForceNewton.reset();
        doc.setScene(s);
        // The base 4 cm along -y: finger 1 falls about 13 mm short of its contact.
        doc.translateHand(Eigen::Vector3d(0, -0.04, 0));
        const widgets::HandTrack& h = *doc.hand();
        QVERIFY(!h.fingerReached(0));
        QVERIFY(h.fingerReached(1) && h.fingerReached(2));
        bool over = false;
        for (int q = 0; q < h.model().dof(); ++q) over = over || h.overLimit(q);
        QVERIFY(over);
        compareToBaseline(renderWithHand(doc), "hand-limits");
    }

    void conesOnly() { overlayBaseline(&widgets::ViewOptions::cones, "cones", false); }
    void forcesOnly() {
        widgets::GraspDocument doc;
        QVERIFY(load(doc, "default.trigrasp.json"));
        auto o = only(nullptr);
        o.manipulationForces = o.internalForces = o.finalForces = true;
        // Lifted clear of the table, then tilted: forces change with the pose.
        doc.translate(Eigen::Vector3d(0, 0, 0.05));
        doc.rotateAboutCentre(Eigen::Vector3d(1, 0, 0), 0.4);
        QVERIFY(doc.collisions().empty());
        doc.setViewOptions(o);
        const QString failure = test::checkBaseline(render(doc), "forces");
        QVERIFY2(failure.isEmpty(), qPrintable(failure));
    }
    void basisOnly() { overlayBaseline(&widgets::ViewOptions::basis, "basis", false); }
    void screwAxisOnly() { overlayBaseline(&widgets::ViewOptions::screwAxis, "screw-axis", true); }

    void infeasibleBanner() {
        // Finger limits far below the weight: the banner names the finger and its limit.
        widgets::GraspDocument doc;
        QVERIFY(load(doc, "default.trigrasp.json"));
        auto s = doc.scene();
        for (auto& f : s.fingers) f.maxForceNewton = 0.5;
        doc.setScene(s);
        QVERIFY(doc.hasSolution());
        QVERIFY(!doc.solution().feasible);
        QCOMPARE(doc.solution().failure, grasp::StepFailure::OverForceLimit);
        // The named finger, and only it, is marked in the view.
        for (int i = 0; i < 3; ++i)
            QCOMPARE(doc.viewState().fingers[i].failing, doc.solution().failingFinger == i + 1);
        QVERIFY(doc.solution().failingFinger >= 1);
        const QString failure = test::checkBaseline(render(doc), "infeasible-banner");
        QVERIFY2(failure.isEmpty(), qPrintable(failure));
    }

    void lowFrictionForcesShowThroughTheFingers() {
        // mu0 = 0.15: the cones are narrow and, with the force arrows, lie
        // along the fingers; the capsules are see-through so they stay in view.
        widgets::GraspDocument doc;
        QVERIFY(load(doc, "default.trigrasp.json"));
        auto s = doc.scene();
        s.friction.mu0 = 0.15;
        doc.setScene(s);
        QVERIFY(doc.hasSolution());
        const QString failure = test::checkBaseline(render(doc), "low-friction");
        QVERIFY2(failure.isEmpty(), qPrintable(failure));
    }

    void collisionHighlight() {
        // Pushed 2 cm into the table: the object and the table collide.
        widgets::GraspDocument doc;
        QVERIFY(load(doc, "default.trigrasp.json"));
        QVERIFY(doc.collisions().empty());
        doc.translate(Eigen::Vector3d(0, 0, -0.02));
        QVERIFY(!doc.collisions().empty());
        QVERIFY(doc.viewState().tableColliding);
        QVERIFY(!doc.graspOk());
        const QString failure = test::checkBaseline(render(doc), "collision");
        QVERIFY2(failure.isEmpty(), qPrintable(failure));
    }

    // The legend wraps its lines in a narrow view instead of running past its
    // edge (a 1024 px window leaves the view ~330 px; "cones: green room to
    // spare, amber on the safety limit, red outside" was cut). Same font in
    // both views (by the shorter side): only the width differs.
    void legendWrapsInANarrowView() {
        widgets::GraspDocument doc;
        QVERIFY(load(doc, "default.trigrasp.json"));
        doc.setViewSize(QSize(1280, 330));
        const QImage wide = doc.viewState().legend.image;
        doc.setViewSize(QSize(330, 330));
        const QImage narrow = doc.viewState().legend.image;
        QVERIFY(!wide.isNull() && !narrow.isNull());
        QVERIFY2(wide.width() > 330,
                 qPrintable(QString::number(wide.width())));  // the long lines need more
        QVERIFY(narrow.width() <= 330);
        QVERIFY2(narrow.height() > wide.height(),
                 qPrintable(QString("%1 against %2").arg(narrow.height()).arg(wide.height())));
    }

    void paintingAllocatesNothing() {
        // Renderer::render for a state that changes pose, forces and text
        // between frames: after the first frame (mesh upload, overlay
        // textures, the hand's meshes) a frame allocates nothing.
        widgets::GraspDocument doc;
        QVERIFY(load(doc, "default.trigrasp.json", true));
        QVERIFY(doc.viewState().hand.shown);
        widgets::OffscreenView view;
        QString error;
        QVERIFY2(view.create(QSize(320, 240), &error), qPrintable(error));
        doc.setViewSize(QSize(320, 240));
        widgets::Camera camera;
        camera.frame(doc.viewState().objectCentre, doc.viewState().objectRadius);
        view.render(doc.viewState(), camera, false);
        long during = 0;
        for (int i = 0; i < 10; ++i) {
            // Still and drag frames alike (the drag frame takes the
            // single-sampled target and the cluster culling path).
            const auto quality = i % 2 ? widgets::FrameQuality::Drag : widgets::FrameQuality::Still;
            doc.rotateAboutCentre(Eigen::Vector3d(1, 0, 0), 0.01);  // outside the paint path
            view.render(doc.viewState(), camera, false, quality);   // uploads the new legend once
            const long before = test::allocations.load();
            view.render(doc.viewState(), camera, false, quality);
            during += test::allocations.load() - before;
        }
        QCOMPARE(during, 0L);
        // The counter does see allocations.
        const long before = test::allocations.load();
        doc.rotateAboutCentre(Eigen::Vector3d(1, 0, 0), 0.01);
        QVERIFY(test::allocations.load() > before);
    }

    void objectIsVisible() {
        // Not a blank frame: a good share of pixels differ from the background
        // and the object is shaded (many distinct grey levels).
        widgets::GraspDocument doc;
        QVERIFY(load(doc, "default.trigrasp.json"));
        widgets::ViewOptions bare;
        bare.cones = bare.basis = bare.grid = bare.axes = bare.fingers = false;
        bare.manipulationForces = bare.internalForces = bare.finalForces = false;
        doc.setViewOptions(bare);
        const QImage img = render(doc).convertToFormat(QImage::Format_RGB32);
        const QRgb background = img.pixel(0, img.height() / 2);
        QSet<QRgb> colours;
        long differing = 0;
        for (int y = 0; y < img.height(); ++y)
            for (int x = 0; x < img.width(); ++x) {
                colours.insert(img.pixel(x, y));
                if (img.pixel(x, y) != background) ++differing;
            }
        QVERIFY2(differing > img.width() * img.height() / 20,
                 "object covers less than 5% of the frame");
        QVERIFY2(colours.size() > 50, "frame is nearly flat: the object is not lit");
    }
};

int main(int argc, char** argv) {
    QSurfaceFormat::setDefaultFormat(widgets::defaultSurfaceFormat());
    QGuiApplication app(argc, argv);
    RenderTest t;
    return QTest::qExec(&t, argc, argv);
}

#include "tst_render.moc"
