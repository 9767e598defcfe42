// libFuzzer target: any byte string through the trigrasp.problem/1 reader.
// Every input either parses or is rejected with one InputError whose message
// is one line naming a field and what was expected; a parsed problem's grasp is
// either built and its steps solved with finite or flagged results, or
// rejected the same way. Nothing else may escape, crash or hang.
#include <cmath>
#include <cstdint>
#include <cstdlib>

#include "grasp/GraspTracker.h"
#include "problem/Problem.h"

using namespace trigrasp;

namespace {

// One line, "FIELD: expected ..." or "FIELD: missing ..." (a FIELD may be an
// odd key of the input, escaped, even one that holds ": ").
void checkMessage(const grasp::InputError& e) {
    const std::string m = e.what();
    if (m.empty() || m.find('\n') != std::string::npos) std::abort();
    if (m.find(": expected") == std::string::npos && m.find(": missing") == std::string::npos)
        std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    problem::Problem p;
    try {
        p = problem::parseProblem(QByteArray(reinterpret_cast<const char*>(data), qsizetype(size)));
    } catch (const grasp::InputError& e) {
        checkMessage(e);
        return 0;
    }
    try {
        const grasp::GraspTracker t(p.spec);
        grasp::ForceSolution s;
        for (const problem::ProblemStep& step : p.steps) {
            t.update(step.fingertips, step.wrench, s);
            // A feasible step has a finite, non-negative k and finite forces.
            if (s.feasible && !(std::isfinite(s.k) && s.k >= 0)) std::abort();
            if (s.feasible)
                for (const grasp::Vec3& f : s.finalForce)
                    if (!f.allFinite()) std::abort();
        }
    } catch (const grasp::InputError& e) {
        checkMessage(e);
    }
    return 0;
}
