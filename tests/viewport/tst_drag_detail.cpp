// Drag-time level of detail: while the pointer moves a large mesh is drawn
// from its decimated copy (scene/Decimate.h), at rest in full; the two
// pictures agree but for a thin seam of pixels along the outline.
#include <QtTest>
#include <cmath>

#include "document/GraspDocument.h"
#include "scene/MeshCleanup.h"
#include "viewport/OffscreenView.h"

using namespace trigrasp;

namespace {

/// A closed torus (major radius R, tube radius r) of 2 * NU * NV triangles, resting on z = 0.
scene::MeshPtr torus(double R, double r, int nu, int nv) {
    scene::RawMesh raw;
    for (int i = 0; i < nu; ++i)
        for (int j = 0; j < nv; ++j) {
            const double a = 2 * M_PI * i / nu, b = 2 * M_PI * (j + 0.5) / nv;
            raw.positions.emplace_back((R + r * std::cos(b)) * std::cos(a),
                                       (R + r * std::cos(b)) * std::sin(a), r + r * std::sin(b));
        }
    const auto at = [&](int i, int j) {
        return std::uint32_t(((i + nu) % nu) * nv + (j + nv) % nv);
    };
    for (int i = 0; i < nu; ++i)
        for (int j = 0; j < nv; ++j) {
            raw.triangles.push_back({at(i, j), at(i + 1, j), at(i + 1, j + 1)});
            raw.triangles.push_back({at(i, j), at(i + 1, j + 1), at(i, j + 1)});
        }
    scene::CleanupReport report;
    return std::make_shared<scene::TriangleMesh>(scene::cleanupMesh(std::move(raw), report));
}

}  // namespace

class DragDetail : public QObject {
    Q_OBJECT
private slots:
    void initTestCase() {
        qputenv("TRIGRASP_MSAA", "0");  // both frames single-sampled: only the geometry differs
    }

    void dragFramesDrawTheCoarseCopy() {
        const scene::MeshPtr mesh = torus(0.04, 0.012, 410, 123);  // 100,860 triangles
        QVERIFY(mesh->watertight);
        widgets::GraspDocument doc;
        QVERIFY2(doc.openMesh("torus.ply", mesh, 1.0).isEmpty(), "contacts were not placed");
        widgets::OffscreenView view;
        QString error;
        if (!view.create(QSize(640, 480), &error)) QSKIP(qPrintable(error));
        doc.setViewSize(view.size());
        widgets::Camera camera;
        camera.frame(doc.viewState().objectCentre, doc.viewState().objectRadius * 1.3f);
        const QImage still =
            view.render(doc.viewState(), camera, true, widgets::FrameQuality::Still);
        QCOMPARE(view.meshTriangles(widgets::FrameQuality::Still), mesh->triangles.size());
        const QImage drag = view.render(doc.viewState(), camera, true, widgets::FrameQuality::Drag);
        const std::size_t coarse = view.meshTriangles(widgets::FrameQuality::Drag);
        QVERIFY2(coarse <= widgets::Renderer::kDragTriangles * 5 / 4 &&
                     coarse >= widgets::Renderer::kDragTriangles / 2,
                 QByteArray::number(qulonglong(coarse)));
        // The same picture: few pixels differ visibly (more than 24 of 255 in
        // a channel), along the outline where the coarse copy's chords meet
        // the background.
        int differ = 0;
        for (int y = 0; y < still.height(); ++y)
            for (int x = 0; x < still.width(); ++x) {
                const QColor a = still.pixelColor(x, y), b = drag.pixelColor(x, y);
                const int d =
                    std::max({std::abs(a.red() - b.red()), std::abs(a.green() - b.green()),
                              std::abs(a.blue() - b.blue())});
                differ += d > 24;
            }
        const int pixels = still.width() * still.height();
        QVERIFY2(differ < pixels / 100,
                 qPrintable(QString("%1 of %2 pixels differ").arg(differ).arg(pixels)));
    }
};

QTEST_MAIN(DragDetail)
#include "tst_drag_detail.moc"
