// JSON mapping of the trigrasp.problem/1 and trigrasp.solution/1 formats
// (issue 3 contract), shared by `trigrasp-cli solve` and any GUI import.
#pragma once

#include "grasp/GraspTracker.h"

#include <QByteArray>
#include <QJsonObject>
#include <vector>

namespace trigrasp::cli {

struct ProblemStep {
    grasp::Triple fingertips{};
    grasp::Wrench wrench = grasp::Wrench::Zero();
};

struct Problem {
    grasp::GraspSpec spec;
    std::vector<ProblemStep> steps;
};

/// Parses the text of a trigrasp.problem/1 document. Throws
/// grasp::InputError("<field>: expected ..., got ...") on any bad input,
/// NaN/Infinity literals and overflowing numbers such as 1e999 included.
inline Problem parseProblem(const QByteArray& text);

inline QJsonObject stepJson(const grasp::ForceSolution& s, const grasp::GraspSpec& spec);

/// The whole trigrasp.solution/1 document for a problem.
inline QJsonObject solveProblem(const Problem& problem);

}  // namespace trigrasp::cli

// Header-only so the GUI can use it without a library of its own.
#include "SolveJsonParse.h"
#include "SolveJsonWrite.h"
