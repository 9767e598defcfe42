// Operation counts of the per-frame pipeline measured by running it on the
// counting scalar (docs/algorithm.md, operation counts), beside the paper's Table 1.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "grasp/CountingScalar.h"

namespace trigrasp::grasp {

struct StageCount {
    std::string stage;              ///< manipulation_force, rotation_general, ..., total
    OpCounts project;               ///< measured on this project's code
    std::optional<OpCounts> paper;  ///< Table 1, where the paper has the row
};

/// Rows in order: manipulation_force, rotation_general, rotation_translation,
/// rotation_axis_in_plane, rotation_axis_along_edge, grasping_force,
/// internal_force, total (manipulation + the costliest of the four rotation
/// rows + grasping + internal, the paper's worst-case path), then rows the
/// paper has no figure for: rotation_triad (robust fallback), diagnostics
/// (screw axis point and pitch, rigidity residual, cone margins), and
/// paper_reduced_manipulation_force (eqs 21-24 with A1 run on the counter).
/// Throws std::logic_error if an input meant for a case takes another one.
std::vector<StageCount> measureOperationCounts();

}  // namespace trigrasp::grasp
