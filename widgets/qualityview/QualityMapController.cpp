#include "qualityview/QualityMapController.h"

#include <thread>

#include "document/GraspDocument.h"

namespace trigrasp::widgets {

QualityMapController::QualityMapController(GraspDocument* doc, QObject* parent)
    : QObject(parent),
      doc_(doc),
      computer_(std::make_unique<QualityMapComputer>(
          int(std::max(1u, std::thread::hardware_concurrency())))) {
    for (auto signal : {&GraspDocument::solutionChanged, &GraspDocument::graspRebuilt,
                        &GraspDocument::sceneReplaced, &GraspDocument::contactsCleared})
        connect(doc_, signal, this, &QualityMapController::refresh);
}

QualityMapController::~QualityMapController() = default;

void QualityMapController::setEnabled(bool on) {
    if (on == enabled_) return;
    enabled_ = on;
    if (!on) {
        clear();
        return;
    }
    refresh();
}

void QualityMapController::clear() {
    posted_.reset();
    shownInput_.reset();
    item_.shown = false;
    doc_->setQualityMap(item_);
    emit mapShown();
}

void QualityMapController::setMeasure(quality::Measure measure) {
    if (measure == measure_) return;
    measure_ = measure;
    refresh();
}

void QualityMapController::setFinger(int finger) {
    if (finger == finger_ || finger < 0 || finger > 2) return;
    finger_ = finger;
    refresh();
}

bool QualityMapController::sameMap(const QualityMapInput& a, const QualityMapInput& b) const {
    if (a.samples != b.samples || a.finger != b.finger || a.measure != b.measure ||
        a.grasp.mu != b.grasp.mu || a.grasp.edges != b.grasp.edges ||
        a.grasp.characteristicLength != b.grasp.characteristicLength ||
        a.grasp.centerOfMass != b.grasp.centerOfMass)
        return false;
    for (int i = 0; i < 3; ++i)
        if (i != a.finger && (a.grasp.contacts[i].position != b.grasp.contacts[i].position ||
                              a.grasp.contacts[i].normalInward != b.grasp.contacts[i].normalInward))
            return false;
    return true;
}

void QualityMapController::refresh() {
    if (!enabled_) return;
    std::optional<QualityMapInput> input =
        inputs_.mapInput(*doc_, finger_, measure_, quality::kDefaultEdges);
    if (!input) {
        clear();
        return;
    }
    // The dragged contact's own moves change nothing: the map is of its
    // possible places, with the other two where they are.
    if (posted_ && sameMap(*posted_, *input)) return;
    posted_ = input;
    const int generation = ++generation_;
    worker_.post([this, input = std::move(*input), generation]() mutable {
        QualityMapValues values = computer_->compute(input);
        QMetaObject::invokeMethod(
            this,
            [this, input = std::move(input), values = std::move(values), generation]() mutable {
                show(std::move(input), std::move(values), generation);
            },
            Qt::QueuedConnection);
    });
    emit mapPosted();
}

void QualityMapController::show(QualityMapInput input, QualityMapValues values, int generation) {
    if (!enabled_ || generation < shownGeneration_) return;
    shownGeneration_ = generation;
    item_.points = mapPoints(*input.samples, values, inputs_.mapOffset());
    item_.splatRadius = inputs_.splatRadius();
    item_.shown = true;
    ++item_.version;
    shownInput_ = std::move(input);
    shownValues_ = std::move(values);
    doc_->setQualityMap(item_);
    emit mapShown();
}

}  // namespace trigrasp::widgets
