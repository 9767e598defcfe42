#include "document/ViewStateBuilder.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace trigrasp::widgets {
namespace {

QVector3D toQt(const Eigen::Vector3d& v) { return {float(v.x()), float(v.y()), float(v.z())}; }

QMatrix4x4 toQt(const Eigen::Isometry3d& p) {
    QMatrix4x4 m;
    for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c) m(r, c) = float(p.matrix()(r, c));
    return m;
}

void markCollisions(const std::vector<scene::CollisionPair>& pairs, ViewState& v) {
    v.objectColliding = v.tableColliding = false;
    for (auto& f : v.fingers) f.colliding = false;
    for (int i = 0; i < v.boxCount; ++i) v.boxes[i].colliding = false;
    for (const auto& pair : pairs)
        for (const scene::BodyId& b : {pair.a, pair.b}) {
            switch (b.kind) {
                case scene::BodyKind::Object:
                    v.objectColliding = true;
                    break;
                case scene::BodyKind::Table:
                    v.tableColliding = true;
                    break;
                case scene::BodyKind::Box:
                    if (b.index >= 1 && b.index <= v.boxCount)
                        v.boxes[b.index - 1].colliding = true;
                    break;
                case scene::BodyKind::Finger:
                    if (b.index >= 1 && b.index <= 3) v.fingers[b.index - 1].colliding = true;
                    break;
                case scene::BodyKind::HandLink:
                    break;  // the hand's parts (HandTrack::fillView)
            }
        }
}

}  // namespace

float metresPerNewton(const grasp::ForceSolution& s, double objectRadius) {
    double largest = 0;
    for (int i = 0; i < 3; ++i)
        largest = std::max({largest, s.finalForce[i].norm(), s.manipulationForce[i].norm()});
    // Longest arrow about the object's size; the legend states the scale.
    return largest > 0 ? float(objectRadius * 0.9 / largest) : 0.01f;
}

void buildViewState(const ViewInputs& in, ViewState& v) {
    const scene::Scene& scene = in.scene;
    const Eigen::Isometry3d& pose = in.worldFromObject;
    const grasp::ForceSolution* solution = in.solution;
    v.mesh = in.mesh;
    v.worldFromObject = toQt(pose);
    const double radius = in.mesh ? 0.5 * in.mesh->diagonal() : 0.1;
    const Eigen::Vector3d centre =
        in.mesh ? Eigen::Vector3d(0.5 * (in.mesh->boundsMin + in.mesh->boundsMax))
                : Eigen::Vector3d::Zero();
    v.objectRadius = float(radius);
    v.objectCentre = toQt(pose * centre);
    v.hasTable = scene.environment.hasTable;
    v.tableZ = float(scene.environment.tableHeight);
    v.tableCentre = toQt(scene.object.worldFromObject * centre);
    v.boxCount = int(std::min<std::size_t>(scene.environment.boxes.size(), v.boxes.size()));
    for (int i = 0; i < v.boxCount; ++i) {
        v.boxes[i].worldFromBox = toQt(scene.environment.boxes[i].worldFromBox);
        v.boxes[i].halfExtents = toQt(scene.environment.boxes[i].halfExtents);
    }
    const double mu = scene.friction.mu0 * scene.friction.safetyFactor;
    v.mu0 = float(scene.friction.mu0);
    v.muSafety = float(mu);
    v.coneHeight = float(radius * 0.45);
    v.metresPerNewton = solution ? metresPerNewton(*solution, radius) : 0.01f;
    for (int i = 0; i < 3; ++i) {
        FingerItem& f = v.fingers[i];
        f.placed = i < in.placedContacts;
        f.tip = toQt(pose * scene.contacts[i].position);
        f.normalInward = toQt(pose.linear() * scene.contacts[i].normalInward);
        f.capsuleRadius = float(scene.fingers[i].capsuleRadius);
        f.capsuleLength = float(scene.fingers[i].capsuleLength);
        f.hasForces = solution != nullptr;
        f.critical = solution && solution->criticalFinger == i + 1;
        f.failing = solution && !solution->feasible && solution->failingFinger == i + 1;
        if (solution) {
            f.manipulation = toQt(solution->manipulationForce[i]);
            f.internal = toQt(solution->k * solution->graspForce[i]);
            f.final = toQt(solution->finalForce[i]);
            // Margin in degrees against the safety cone's half-angle.
            const double half = std::atan(mu) * 180.0 / M_PI;
            // Round-off of the critical finger's zero margin (-1e-15) is on the surface.
            const double ratio = solution->marginsDegree[i] / std::max(half, 1e-9);
            f.marginRatio =
                float(std::clamp(ratio > -1e-9 ? std::max(ratio, 0.0) : ratio, -1.0, 1.0));
        } else {
            f.marginRatio =
                std::numeric_limits<float>::quiet_NaN();  // no forces: no margin to colour
        }
    }
    markCollisions(in.collisions, v);
    v.hasScrewAxis = solution && solution->displacement.hasAxisPoint;
    if (v.hasScrewAxis) {
        v.screwPoint = toQt(solution->displacement.axisPoint);
        v.screwDirection = toQt(solution->displacement.axis);
    }
}

}  // namespace trigrasp::widgets
