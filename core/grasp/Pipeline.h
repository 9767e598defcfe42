// The per-frame stages, generic over the scalar; double is instantiated once
// in Pipeline.cpp, the counting scalar in OpCount.cpp.
#pragma once

#include "grasp/DisplacementT.h"
#include "grasp/ForceStagesT.h"
#include "grasp/ManipulationForceT.h"
#include "grasp/ScrewT.h"

namespace trigrasp::grasp {

extern template void manipulationForceT<double>(const Tri<double>&, const Tri<double>&, const V3<double>&, const V3<double>&,
                                                Tri<double>&);
extern template void displacementT<double>(const FrameModelT<double>&, const Tri<double>&, DisplacementT<double>&);
extern template void screwParametersT<double>(const FrameModelT<double>&, const Tri<double>&, DisplacementT<double>&,
                                              ScrewT<double>&);
extern template void graspForceT<double>(const FrameModelT<double>&, const Tri<double>&, const M3<double>&,
                                         Tri<double>&, Tri<double>&);
extern template void internalForceT<double>(const FrameModelT<double>&, const Tri<double>&, const Tri<double>&,
                                            const Tri<double>&, InternalT<double>&);
extern template void coneMarginsT<double>(const FrameModelT<double>&, const Tri<double>&, const Tri<double>&,
                                          double[3], double[3]);
extern template double rigidityResidualT<double>(const FrameModelT<double>&, const Tri<double>&);

}  // namespace trigrasp::grasp
