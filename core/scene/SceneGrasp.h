// The scene's grasp as core/grasp takes it: contacts mapped from the object
// frame by the initial pose (the task frame), friction and finger limits.
#pragma once

#include "grasp/GraspTypes.h"
#include "scene/Scene.h"

namespace trigrasp::scene {

/// Force limits are set only when all three fingers have one.
grasp::GraspSpec graspSpec(const Scene& scene);

}  // namespace trigrasp::scene
