#include "scenequality/SceneQuality.h"

#include <limits>

#include "quality/HoldingMeasure.h"
#include "quality/WrenchSpace.h"
#include "scene/Distance.h"
#include "scene/MeshTree.h"
#include "scene/SceneGrasp.h"

namespace trigrasp::quality {

SceneObject sceneObject(const scene::Scene& s, const scene::TriangleMesh& mesh,
                        const scene::MassProperties& props) {
    SceneObject o;
    o.scene = s;
    o.centerOfMass = scene::objectCenterOfMass(s.object, props);
    o.characteristicLength = characteristicLength(mesh.vertices, o.centerOfMass);
    o.weightNewton = scene::objectMass(s.object, props) * s.environment.gravity.norm();
    return o;
}

WrenchGrasp wrenchGrasp(const SceneObject& object, const std::array<grasp::Contact, 3>& contacts,
                        double mu, int edges) {
    WrenchGrasp g;
    g.contacts = contacts;
    g.centerOfMass = object.centerOfMass;
    g.mu = mu;
    g.characteristicLength = object.characteristicLength;
    g.edges = edges;
    return g;
}

HoldingQuality sceneHolding(const SceneObject& object,
                            const std::array<grasp::Contact, 3>& contacts) {
    return sceneHolding(object, contacts, object.scene.friction.mu0);
}

HoldingQuality sceneHolding(const SceneObject& object,
                            const std::array<grasp::Contact, 3>& contacts, double mu) {
    scene::Scene s = object.scene;
    s.contacts = contacts;
    s.friction.mu0 = mu;  // the perturbed friction enters the cones
    const grasp::GraspSpec spec = scene::graspSpec(s);
    const Vec3 com = s.object.worldFromObject * object.centerOfMass;
    return holdingQuality(spec, com, s.environment.gravity, object.weightNewton);
}

SurfaceProjector surfaceProjector(std::shared_ptr<const scene::MeshTree> tree, double radius) {
    return [tree = std::move(tree), radius](const Vec3& p, grasp::Contact& out) {
        double best = std::numeric_limits<double>::infinity();
        tree->forEachNearSegment(p, p, radius, [&](const scene::MeshTree::Tri& t) {
            const Vec3 q = scene::geom::closestOnTriangle(p, t.a, t.b, t.c);
            const double d = (q - p).squaredNorm();
            const Vec3 n = (t.b - t.a).cross(t.c - t.a);
            if (d < best && n.squaredNorm() > 0.0) {
                best = d;
                out = {q, -n.normalized()};
            }
        });
        return best < std::numeric_limits<double>::infinity();
    };
}

RobustResult sceneRobustQuality(const SceneObject& object,
                                std::shared_ptr<const scene::MeshTree> tree,
                                const std::array<grasp::Contact, 3>& contacts, Measure measure,
                                const RobustOptions& options, int edges) {
    const WrenchGrasp g = wrenchGrasp(object, contacts, object.scene.friction.mu0, edges);
    const auto project =
        surfaceProjector(std::move(tree), 2.0 * options.dpos + 1e-6 * object.characteristicLength);
    const auto holdingAt = [&](const WrenchGrasp& p) {
        return holdingValue(sceneHolding(object, p.contacts, p.mu), measure);
    };
    return robustQuality(g, measure, options, project, holdingAt);
}

}  // namespace trigrasp::quality
