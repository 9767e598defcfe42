// The pipeline for one state, stage by stage, as the classroom step-through
// shows it: the paper's equation numbers, the formula, the inputs and the
// numbers, all read from the tracker and its solution (nothing recomputed
// here but the display of W's inputs).
#pragma once

#include <QString>
#include <QStringList>
#include <vector>

#include "grasp/GraspTracker.h"
#include "viewport/ViewState.h"

namespace trigrasp::widgets {

class HandTrack;

struct PipelineStep {
    QString title;
    QString equations;  ///< "eqs 1, 2, 5"
    QString formula;    ///< plain text with Unicode
    QStringList inputs;
    QStringList numbers;
    ViewOptions highlight;  ///< what the viewport shows for this step
};

struct PipelineState {
    const grasp::GraspTracker* tracker = nullptr;
    grasp::Triple tipsNow{};
    grasp::Wrench wrench = grasp::Wrench::Zero();
    const grasp::ForceSolution* solution = nullptr;
    const HandTrack* hand = nullptr;  ///< the scene's hand: step 8, its joint torques
};

std::vector<PipelineStep> pipelineSteps(const PipelineState& state);

}  // namespace trigrasp::widgets
