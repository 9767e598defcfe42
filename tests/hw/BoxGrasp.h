// Test helper: the grasp of assets/scenes/box.trigrasp.json in the hand frame
// (object at the origin), and its weight.
#pragma once

#include "grasp/GraspTypes.h"
#include "hw/teleop/TeleopLoad.h"

inline trigrasp::grasp::GraspSpec boxGraspSpec() {
    using trigrasp::grasp::Vec3;
    trigrasp::grasp::GraspSpec spec;
    spec.contacts[0] = {Vec3(0.03, 0.0, 0.05), Vec3(-1, 0, 0)};
    spec.contacts[1] = {Vec3(-0.014434, 0.025, 0.05), Vec3(0, -1, 0)};
    spec.contacts[2] = {Vec3(-0.014434, -0.025, 0.05), Vec3(0, 1, 0)};
    spec.friction.mu0 = 0.8;
    return spec;
}

inline trigrasp::hw::TeleopLoad boxLoad() {
    trigrasp::hw::TeleopLoad load;
    load.massKg = 0.1;
    load.centerOfMassInitial = trigrasp::grasp::Vec3(0.0, 0.0, 0.05);
    return load;
}
