#include "FrameBench.h"

#include <Eigen/Geometry>
#include <QElapsedTimer>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "document/GraspDocument.h"
#include "viewport/OffscreenView.h"

namespace trigrasp::app {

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
    const Eigen::Vector3d centre = start * doc.centreOfMassObject();
    const double radius = doc.viewState().objectRadius;

    std::vector<double> ms(std::size_t(o.benchFrames)), updateMs(ms.size());
    // Warm-up frames: upload the mesh, compile the shaders, create both targets.
    view.render(doc.viewState(), camera, false, widgets::FrameQuality::Still);
    view.render(doc.viewState(), camera, false, widgets::FrameQuality::Drag);
    view.finish();
    QElapsedTimer timer;
    for (int i = 0; i < o.benchFrames; ++i) {
        timer.start();
        // A drag step: a slow rotation about a tilted axis and a small sway.
        const double t = double(i) / std::max(o.benchFrames - 1, 1);
        Eigen::Isometry3d pose =
            Eigen::Translation3d(centre +
                                 Eigen::Vector3d(0.2 * radius * std::sin(6.28 * t), 0, 0)) *
            Eigen::AngleAxisd(1.2 * t, Eigen::Vector3d(0.3, 0.2, 1).normalized()) *
            Eigen::Translation3d(-centre) * start;
        doc.setPose(pose);  // tracker update and collision query
        updateMs[std::size_t(i)] = double(timer.nsecsElapsed()) * 1e-6;
        view.render(doc.viewState(), camera, false, widgets::FrameQuality::Drag);
        view.finish();
        ms[std::size_t(i)] = double(timer.nsecsElapsed()) * 1e-6;
    }
    // The frame at rest after the drag, anti-aliased like a screenshot.
    std::vector<double> stillMs(std::size_t(std::clamp(o.benchFrames / 6, 1, 10)));
    for (double& t : stillMs) {
        timer.start();
        view.render(doc.viewState(), camera, false, widgets::FrameQuality::Still);
        view.finish();
        t = double(timer.nsecsElapsed()) * 1e-6;
    }
    std::sort(stillMs.begin(), stillMs.end());
    std::sort(ms.begin(), ms.end());
    std::sort(updateMs.begin(), updateMs.end());
    const double median = ms[ms.size() / 2];
    const double p95 =
        ms[std::min(ms.size() - 1, std::size_t(std::ceil(0.95 * double(ms.size())) - 1))];
    const std::size_t triangles = doc.mesh() ? doc.mesh()->triangles.size() : 0;
    // update_median_ms: the document part of a drag frame (tracker, collision
    // query, view state); drag_triangles: what a drag frame draws of the
    // object (the decimated copy of a large mesh); drag_msaa_samples: the
    // multisampling of drag frames (0, none, on a software rasteriser);
    // still_*: the anti-aliased full-detail frame drawn at rest.
    std::printf(
        "{\"frames\": %d, \"triangles\": %zu, \"median_ms\": %.3f, \"p95_ms\": %.3f, "
        "\"update_median_ms\": %.3f, \"drag_triangles\": %zu, \"drag_msaa_samples\": %d, "
        "\"still_median_ms\": %.3f, \"still_triangles\": %zu, \"still_msaa_samples\": %d, "
        "\"renderer\": \"%s\"}\n",
        o.benchFrames, triangles, median, p95, updateMs[updateMs.size() / 2],
        view.meshTriangles(widgets::FrameQuality::Drag), view.samples(widgets::FrameQuality::Drag),
        stillMs[stillMs.size() / 2], view.meshTriangles(widgets::FrameQuality::Still),
        view.samples(widgets::FrameQuality::Still),
        qPrintable(QString(view.rendererName())
                       .replace(QLatin1Char('\\'), QLatin1String("\\\\"))
                       .replace(QLatin1Char('"'), QLatin1String("\\\""))));
    return 0;
}

}  // namespace trigrasp::app
