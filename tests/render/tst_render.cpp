// Baseline-image tests of the offscreen renderer (run under Xvfb).
#include "ImageCompare.h"

#include "document/GraspDocument.h"
#include "viewport/OffscreenView.h"

#include <QGuiApplication>
#include <QSurfaceFormat>
#include <QtTest>

using namespace trigrasp;

class RenderTest : public QObject {
    Q_OBJECT
private:
    QImage render(widgets::GraspDocument& doc, QSize size = QSize(640, 480)) {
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
        camera.frame(doc.viewState().objectCentre, doc.viewState().objectRadius * 1.3f);
        return view.render(doc.viewState(), camera);
    }
    bool load(widgets::GraspDocument& doc, const char* scene) {
        QString error;
        const bool ok = doc.loadScene(QStringLiteral(TRIGRASP_SOURCE_DIR "/assets/scenes/") + scene, &error);
        if (!ok) qWarning("%s", qPrintable(error));
        return ok;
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
        const QImage img = render(doc);
        QVERIFY(!img.isNull());
        const QString failure = test::checkBaseline(img, "default");
        QVERIFY2(failure.isEmpty(), qPrintable(failure));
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
        QVERIFY2(differing > img.width() * img.height() / 20, "object covers less than 5% of the frame");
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
