#include "scene/SceneGrasp.h"

namespace trigrasp::scene {

grasp::GraspSpec graspSpec(const Scene& s) {
    grasp::GraspSpec spec;
    const Eigen::Isometry3d& initial = s.object.worldFromObject;
    for (int i = 0; i < 3; ++i) {
        spec.contacts[i].position = initial * s.contacts[i].position;
        spec.contacts[i].normalInward = initial.linear() * s.contacts[i].normalInward;
    }
    spec.friction = s.friction;
    const auto& f = s.fingers;
    if (f[0].maxForceNewton && f[1].maxForceNewton && f[2].maxForceNewton)
        spec.maxForceNewton =
            std::array<double, 3>{*f[0].maxForceNewton, *f[1].maxForceNewton, *f[2].maxForceNewton};
    return spec;
}

}  // namespace trigrasp::scene
