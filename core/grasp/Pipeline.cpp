#include "grasp/Pipeline.h"

namespace trigrasp::grasp {

template void manipulationForceT<double>(const Tri<double>&, const Tri<double>&, const V3<double>&, const V3<double>&, Tri<double>&);
template void displacementT<double>(const FrameModelT<double>&, const Tri<double>&, DisplacementT<double>&);
template void screwParametersT<double>(const FrameModelT<double>&, const Tri<double>&, DisplacementT<double>&,
                                       ScrewT<double>&);
template void graspForceT<double>(const FrameModelT<double>&, const Tri<double>&, const M3<double>&, Tri<double>&,
                                  Tri<double>&);
template void internalForceT<double>(const FrameModelT<double>&, const Tri<double>&, const Tri<double>&,
                                     const Tri<double>&, InternalT<double>&);
template void coneMarginsT<double>(const FrameModelT<double>&, const Tri<double>&, const Tri<double>&, double[3],
                                   double[3]);
template double rigidityResidualT<double>(const FrameModelT<double>&, const Tri<double>&);

}  // namespace trigrasp::grasp
