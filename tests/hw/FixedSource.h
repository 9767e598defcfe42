// Test helper: a command source that holds the approach targets and asks
// for the same forces on every frame.
#pragma once

#include "hw/link/CommandSource.h"

class FixedSource : public trigrasp::hw::CommandSource {
public:
    trigrasp::hw::Floats9 targets{0.05f, 0.0f,    0.05f,   -0.025f, 0.045f,
                                  0.05f, -0.025f, -0.045f, 0.05f};
    trigrasp::hw::Floats9 forces{-1.0f, 0.0f, 0.0f, 0.5f, -0.866f, 0.0f, 0.5f, 0.866f, 0.0f};
    int computed = 0;

    trigrasp::hw::Floats9 approachTargets() const override { return targets; }
    trigrasp::hw::Verdict compute(const trigrasp::hw::Telemetry&,
                                  trigrasp::hw::Command& out) override {
        ++computed;
        out.tipsM = targets;
        out.forcesN = forces;
        return {};
    }
};
