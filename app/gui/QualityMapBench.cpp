#include "QualityMapBench.h"

#include <QElapsedTimer>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <thread>
#include <vector>

#include "document/GraspDocument.h"
#include "qualityview/DocumentQuality.h"
#include "qualityview/QualityMapController.h"
#include "viewport/OffscreenView.h"

namespace trigrasp::app {

namespace {
double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
}
double p95(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v[std::min(v.size() - 1, std::size_t(std::ceil(0.95 * double(v.size())) - 1))];
}
}  // namespace

int runQualityMapBench(widgets::GraspDocument& doc, const Options& o) {
    quality::Measure measure = widgets::QualityMapController::kDefaultMeasure;
    if (!o.mapMeasure.isEmpty()) {
        const auto m = quality::parseMeasure(o.mapMeasure.toStdString());
        if (!m || std::find(widgets::kMapMeasures.begin(), widgets::kMapMeasures.end(), *m) ==
                      widgets::kMapMeasures.end()) {
            std::fprintf(stderr,
                         "trigrasp: --map-measure expects epsilon_l1, epsilon_linf, gws_volume, "
                         "sigma_min or isotropy, got '%s'\n",
                         qPrintable(o.mapMeasure));
            return 2;
        }
        measure = *m;
    }
    widgets::OffscreenView view;
    QString error;
    if (!view.create(o.size, &error)) {
        std::fprintf(stderr, "trigrasp: %s; run under xvfb-run\n", qPrintable(error));
        return 2;
    }
    widgets::DocumentQuality inputs;
    if (!inputs.mapInput(doc, 0, measure, quality::kDefaultEdges)) {
        std::fprintf(stderr, "trigrasp: --bench-quality-map needs three contacts on a mesh\n");
        return 2;
    }
    doc.setViewSize(o.size);
    widgets::Camera camera;
    camera.frame(doc.viewState().objectCentre, doc.viewState().objectRadius * 1.3f);
    const int threads = int(std::max(1u, std::thread::hardware_concurrency()));
    widgets::QualityMapComputer computer(threads);
    const auto samples = inputs.samples(doc, widgets::DocumentQuality::kMapSamples);
    const grasp::Contact moved = doc.scene().contacts[1];
    view.render(doc.viewState(), camera, false, widgets::FrameQuality::Drag);
    view.finish();

    std::vector<double> mapMs, frameMs, refreshMs;
    widgets::QualityMapItem item;
    item.shown = true;
    QElapsedTimer timer;
    for (int i = 0; i < o.benchQualityMap; ++i) {
        // Contact 2 steps over the samples near where it was (the map of
        // contact 1 depends on it: computed anew), contact 1 is the one dragged.
        const quality::SurfacePoint& s = (*samples)[std::size_t(i * 37) % samples->size()];
        const double t = 0.05 * double(i % 20) / 20.0;
        grasp::Contact c = moved;
        c.position = (1.0 - t) * moved.position + t * s.position;
        c.normalInward = ((1.0 - t) * moved.normalInward + t * s.normalInward).normalized();
        doc.setContact(1, c);
        timer.start();
        const auto input = inputs.mapInput(doc, 0, measure, quality::kDefaultEdges);
        const widgets::QualityMapValues values = computer.compute(*input);
        item.points = widgets::mapPoints(*input->samples, values, inputs.mapOffset());
        item.splatRadius = inputs.splatRadius();
        ++item.version;
        mapMs.push_back(double(timer.nsecsElapsed()) * 1e-6);
        doc.setQualityMap(item);
        QElapsedTimer frame;
        frame.start();
        view.render(doc.viewState(), camera, false, widgets::FrameQuality::Drag);
        view.finish();
        frameMs.push_back(double(frame.nsecsElapsed()) * 1e-6);
        refreshMs.push_back(double(timer.nsecsElapsed()) * 1e-6);
    }
    const double refresh = median(refreshMs);
    // map_*: the map's samples evaluated and coloured (on THREADS threads);
    // frame_*: the drag frame that shows it; refreshes_per_s: 1000 over the
    // median of the two together (the window computes the map on a worker
    // while it keeps drawing, so this is its slowest case).
    std::printf(
        "{\"refreshes\": %d, \"triangles\": %zu, \"samples\": %zu, \"measure\": \"%s\", "
        "\"threads\": %d, \"map_median_ms\": %.3f, \"map_p95_ms\": %.3f, "
        "\"frame_median_ms\": %.3f, \"refresh_median_ms\": %.3f, \"refreshes_per_s\": %.2f}\n",
        o.benchQualityMap, doc.mesh()->triangles.size(), samples->size(),
        quality::measureName(measure), threads, median(mapMs), p95(mapMs), median(frameMs), refresh,
        1000.0 / refresh);
    return 0;
}

}  // namespace trigrasp::app
