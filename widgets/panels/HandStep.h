// Classroom step 8, "Joint torques": tau = J^T ff for the scene's hand with
// the numbers of the current frame (each finger's Jacobian, its final force
// and every joint's torque against its limit).
#pragma once

#include "panels/PipelineSteps.h"

namespace trigrasp::widgets {

class HandTrack;

PipelineStep jointTorqueStep(const HandTrack& hand, const grasp::ForceSolution& solution);

}  // namespace trigrasp::widgets
