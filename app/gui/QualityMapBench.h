// trigrasp --bench-quality-map N [--map-measure NAME]: N refreshes of the
// quality map while contact 1 is dragged and contact 2 moves (so that every
// refresh computes the map anew over its 3 000 surface samples, on every
// core), each shown in a drag frame; prints the times as JSON
// (docs/cli.md, docs/quality.md).
#pragma once

#include "Headless.h"

namespace trigrasp::widgets {
class GraspDocument;
}

namespace trigrasp::app {

int runQualityMapBench(widgets::GraspDocument& document, const Options& options);

}  // namespace trigrasp::app
