// The per-frame entry of the pipeline: an immutable grasp model set once,
// then update(tips, wrench) per frame into a caller-owned ForceSolution.
#pragma once

#include "grasp/FrameModel.h"
#include "grasp/GraspTypes.h"

namespace trigrasp::grasp {

class GraspTracker {
public:
    /// Validates the spec (throws InputError) and computes or validates the
    /// initial grasping force. An infeasible initial grasp does not throw:
    /// initial().feasible is false and update() reports every step infeasible.
    explicit GraspTracker(const GraspSpec& spec);

    const GraspSpec& spec() const { return spec_; }
    const InitialGrasp& initial() const { return initial_; }
    const Triple& tipsInitial() const { return tipsInitial_; }

    /// One full step (docs/algorithm.md sections 3-6). Allocates nothing.
    /// Throws nothing; non-finite input yields feasible = false.
    void update(const Triple& tipsNow, const Wrench& wrench, ForceSolution& out) const;

    /// Slip tolerance on the rigidity residual, relative to the grasp size.
    double slipToleranceMetres() const { return slipTolerance_; }

private:
    GraspSpec spec_;
    InitialGrasp initial_;
    Triple tipsInitial_ = zeroTriple();
    Triple normalsInitial_ = zeroTriple();
    double slipTolerance_ = 0.0;
    FrameModelT<double> frame_;  ///< constants the per-frame stages read
};

/// The per-frame constants of a validated spec and initial grasp (for the
/// operation counter, the benchmarks and the paper-variant comparisons).
FrameModelT<double> makeFrameModel(const GraspSpec& spec, const Triple& unitNormals,
                                   const InitialGrasp& initial);

}  // namespace trigrasp::grasp
