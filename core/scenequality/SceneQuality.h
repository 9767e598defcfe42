// The grasp-quality measures of three contacts on a scene's object
// (docs/quality.md): the object's centre of mass, characteristic length and
// weight, the wrench-space input, the paper's measure at the scene's pose
// and the robust versions with contacts moved along the surface.
// trigrasp-cli quality and synthesize and the window's Quality panel all go
// through here, so that they give the same numbers.
#pragma once

#include <array>
#include <memory>

#include "quality/RobustQuality.h"
#include "scene/MassProperties.h"
#include "scene/Mesh.h"
#include "scene/Scene.h"

namespace trigrasp::scene {
class MeshTree;
}

namespace trigrasp::quality {

/// What a grasp on a scene's object is measured with.
struct SceneObject {
    scene::Scene scene;                 ///< friction, pose, gravity, limits
    Vec3 centerOfMass = Vec3::Zero();   ///< object frame
    double characteristicLength = 0.0;  ///< metres (characteristicLength())
    double weightNewton = 0.0;          ///< mass times |gravity|
};

/// SCENE's object MESH, with its mass properties PROPS.
SceneObject sceneObject(const scene::Scene& scene, const scene::TriangleMesh& mesh,
                        const scene::MassProperties& props);

/// The wrench-space input for CONTACTS (object frame).
WrenchGrasp wrenchGrasp(const SceneObject& object, const std::array<grasp::Contact, 3>& contacts,
                        double mu, int edges);

/// The paper's measure and the holding margin for CONTACTS (object frame),
/// with the scene's friction (its mu0 replaced by MU when given), safety
/// factor, pose, gravity and finger limits.
HoldingQuality sceneHolding(const SceneObject& object,
                            const std::array<grasp::Contact, 3>& contacts);
HoldingQuality sceneHolding(const SceneObject& object,
                            const std::array<grasp::Contact, 3>& contacts, double mu);

/// The nearest surface point of TREE's mesh to a point within RADIUS, with
/// its triangle's inward normal (the robust measures' contacts moved along
/// the surface).
SurfaceProjector surfaceProjector(std::shared_ptr<const scene::MeshTree> tree, double radius);

/// The robust versions of MEASURE for the scene's contacts (robustQuality):
/// friction mu0 +- options.dmu, contacts moved up to options.dpos on TREE's
/// surface, the holding measures at each perturbed grasp.
RobustResult sceneRobustQuality(const SceneObject& object,
                                std::shared_ptr<const scene::MeshTree> tree,
                                const std::array<grasp::Contact, 3>& contacts, Measure measure,
                                const RobustOptions& options, int edges);

}  // namespace trigrasp::quality
