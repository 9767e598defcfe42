// trigrasp --bench-frames N: drives N drag steps through the same path as
// the viewport (pose change, tracker, collision query, render) and prints
// {"frames", "triangles", "median_ms", "p95_ms"} as JSON.
#pragma once

#include "Headless.h"

namespace trigrasp::widgets {
class GraspDocument;
}

namespace trigrasp::app {

int runFrameBench(widgets::GraspDocument& document, const Options& options);

}  // namespace trigrasp::app
