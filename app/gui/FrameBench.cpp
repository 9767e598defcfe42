#include "FrameBench.h"

#include <Eigen/Geometry>
#include <QElapsedTimer>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <vector>

#include "document/GraspDocument.h"
#include "viewport/OffscreenView.h"

namespace trigrasp::app {

namespace {

/// Drag frame I of N: a slow rotation about a tilted axis and a small sway,
/// through the path a drag in the window takes. Returns the frame's time and
/// sets updateMs to its document part (tracker, collision query, view state).
double dragFrame(widgets::GraspDocument& doc, widgets::OffscreenView& view,
                 const widgets::Camera& camera, const Eigen::Isometry3d& start, int i, int n,
                 double& updateMs) {
    QElapsedTimer timer;
    timer.start();
    const Eigen::Vector3d centre = start * doc.centreOfMassObject();
    const double radius = doc.viewState().objectRadius;
    const double t = double(i) / std::max(n - 1, 1);
    const Eigen::Isometry3d pose =
        Eigen::Translation3d(centre + Eigen::Vector3d(0.2 * radius * std::sin(6.28 * t), 0, 0)) *
        Eigen::AngleAxisd(1.2 * t, Eigen::Vector3d(0.3, 0.2, 1).normalized()) *
        Eigen::Translation3d(-centre) * start;
    doc.setPose(pose);  // tracker update and collision query
    updateMs = double(timer.nsecsElapsed()) * 1e-6;
    view.render(doc.viewState(), camera, false, widgets::FrameQuality::Drag);
    view.finish();
    return double(timer.nsecsElapsed()) * 1e-6;
}

void warmUp(widgets::GraspDocument& doc, widgets::OffscreenView& view,
            const widgets::Camera& camera) {
    // Upload the mesh, compile the shaders, create both targets.
    view.render(doc.viewState(), camera, false, widgets::FrameQuality::Still);
    view.render(doc.viewState(), camera, false, widgets::FrameQuality::Drag);
    view.finish();
}

double median(std::vector<double>& v) {
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
}

}  // namespace

int runFrameBench(widgets::GraspDocument& doc, const Options& o) {
    widgets::OffscreenView view;
    QString error;
    if (!view.create(o.size, &error)) {
        std::fprintf(stderr, "trigrasp: %s; run under xvfb-run\n", qPrintable(error));
        return 2;
    }
    doc.setViewSize(o.size);
    widgets::Camera camera;
    camera.frame(doc.viewState().objectCentre, doc.viewState().objectRadius * 1.3f);
    const Eigen::Isometry3d start = doc.worldFromObject();
    // A scene with a hand is measured without it too, frame by frame in
    // turn in the same run: the same scene, mesh and drag, its hand removed
    // (no inverse kinematics, torques, link collisions or link drawing).
    std::unique_ptr<widgets::GraspDocument> bare;
    if (doc.scene().hand) {
        scene::Scene s = doc.scene();
        s.hand.reset();
        bare = std::make_unique<widgets::GraspDocument>();
        bare->setScene(s, doc.mesh(), doc.path());
        bare->setViewSize(o.size);
        warmUp(*bare, view, camera);
    }
    warmUp(doc, view, camera);

    std::vector<double> ms(std::size_t(o.benchFrames)), updateMs(ms.size());
    std::vector<double> bareMs(bare ? ms.size() : 0);
    for (int i = 0; i < o.benchFrames; ++i) {
        const auto k = std::size_t(i);
        ms[k] = dragFrame(doc, view, camera, start, i, o.benchFrames, updateMs[k]);
        double unused = 0;
        if (bare) bareMs[k] = dragFrame(*bare, view, camera, start, i, o.benchFrames, unused);
    }
    // The frame at rest after the drag, anti-aliased like a screenshot.
    QElapsedTimer timer;
    std::vector<double> stillMs(std::size_t(std::clamp(o.benchFrames / 6, 1, 10)));
    for (double& t : stillMs) {
        timer.start();
        view.render(doc.viewState(), camera, false, widgets::FrameQuality::Still);
        view.finish();
        t = double(timer.nsecsElapsed()) * 1e-6;
    }
    std::sort(ms.begin(), ms.end());
    const double dragMedian = ms[ms.size() / 2];
    const double p95 =
        ms[std::min(ms.size() - 1, std::size_t(std::ceil(0.95 * double(ms.size())) - 1))];
    const std::size_t triangles = doc.mesh() ? doc.mesh()->triangles.size() : 0;
    // update_median_ms: the document part of a drag frame (tracker, collision
    // query, view state); drag_triangles: what a drag frame draws of the
    // object (the decimated copy of a large mesh); drag_msaa_samples: the
    // multisampling of drag frames (0, none, on a software rasteriser);
    // still_*: the anti-aliased full-detail frame drawn at rest; with a
    // hand, without_hand_median_ms and hand_ratio (median with / without).
    QString handPart;
    if (bare) {
        const double without = median(bareMs);
        handPart = QStringLiteral(", \"without_hand_median_ms\": %1, \"hand_ratio\": %2")
                       .arg(without, 0, 'f', 3)
                       .arg(dragMedian / without, 0, 'f', 3);
    }
    std::printf(
        "{\"frames\": %d, \"triangles\": %zu, \"median_ms\": %.3f, \"p95_ms\": %.3f, "
        "\"update_median_ms\": %.3f, \"drag_triangles\": %zu, \"drag_msaa_samples\": %d, "
        "\"still_median_ms\": %.3f, \"still_triangles\": %zu, \"still_msaa_samples\": %d%s, "
        "\"renderer\": \"%s\"}\n",
        o.benchFrames, triangles, dragMedian, p95, median(updateMs),
        view.meshTriangles(widgets::FrameQuality::Drag), view.samples(widgets::FrameQuality::Drag),
        median(stillMs), view.meshTriangles(widgets::FrameQuality::Still),
        view.samples(widgets::FrameQuality::Still), qPrintable(handPart),
        qPrintable(QString(view.rendererName())
                       .replace(QLatin1Char('\\'), QLatin1String("\\\\"))
                       .replace(QLatin1Char('"'), QLatin1String("\\\""))));
    return 0;
}

}  // namespace trigrasp::app
