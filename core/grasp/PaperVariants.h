// The paper's own formulas, kept for the teaching comparison and the
// operation counts only (docs/algorithm.md sections 3, 4, 6). Never use them for
// forces sent to a hand: each is wrong in cases the tests show.
#pragma once

#include "grasp/FrameModel.h"
#include "grasp/GraspTypes.h"

namespace trigrasp::grasp {

/// Paper reduced scheme (eqs 21-24, Appendix A eq A1, A2 when R is singular):
/// in equilibrium with Fe but generally carrying internal force.
template <class S>
void paperReducedManipulationT(const Tri<S>& tips, const V3<S>& force, const V3<S>& moment,
                               Tri<S>& fm);

struct PaperK {
    double k = 0;
    std::array<double, 3> bounds{};  ///< per finger, 0 where c2 < 0 (the literal rule)
};

/// Paper literal k rule: bound 0 when c2 < 0, else eq 41; with eq 40
/// k >= -(fm.n)/(fg.n) for every finger. mu is the safety-cone coefficient.
PaperK paperLiteralK(const Triple& fm, const Triple& fg, const Triple& normals, double mu);

/// Paper screw formulas (eqs 26-35, Appendix B) dispatched by testing
/// denominators against an absolute epsilon, without the robust fallback.
Displacement paperScrewDisplacement(const Triple& tipsInitial, const Triple& tipsNow,
                                    double absEps = 1e-10);

extern template void paperReducedManipulationT<double>(const Tri<double>&, const V3<double>&,
                                                       const V3<double>&, Tri<double>&);

}  // namespace trigrasp::grasp
