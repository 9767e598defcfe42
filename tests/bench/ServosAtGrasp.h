// What the DYNAMIXEL benchmarks start the simulated servos from: the toy
// hand's servos at the joint angles that reach the teleop loop's initial
// fingertips (torque on, at the grasp).
#pragma once

#include <cmath>
#include <cstdint>
#include <vector>

#include "../hw/ToyHand.h"
#include "hw/dxlsim/ServoBus.h"
#include "hw/teleop/TeleopLoop.h"

inline std::vector<trigrasp::hw::dxlsim::ServoSpec> servosAtGrasp(
    const ToyHand& hand, const std::vector<trigrasp::hw::ServoChannel>& servos,
    const trigrasp::hw::TeleopLoop& loop) {
    double q[9];
    int bad = -1;
    hand.reach(loop.planned().tipsInitial(), q, bad);
    std::vector<trigrasp::hw::dxlsim::ServoSpec> specs;
    for (const trigrasp::hw::ServoChannel& s : servos)
        specs.push_back({s.id, s.model, std::int32_t(std::lround(s.ticksOf(q[s.qIndex])))});
    return specs;
}
