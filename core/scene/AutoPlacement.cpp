#include "scene/AutoPlacement.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "grasp/GraspTracker.h"
#include "scene/SceneGrasp.h"

namespace trigrasp::scene {
namespace {

struct Candidate {
    Eigen::Vector3d axis;  ///< object frame, unit
    double offset = 0.0;   ///< along the axis from the centre of mass, m
    double phaseRad = 0.0;
};

/// Planes through the centre and shifted by fractions of the object's extent
/// along each axis, each at eight phases over the 120 degrees that repeat.
std::vector<Candidate> candidates(const PlacementRequest& r, const TriangleMesh& mesh) {
    const Eigen::Matrix3d objectFromWorld = r.worldFromObject.linear().transpose();
    std::vector<Candidate> out;
    const std::array<Eigen::Vector3d, 3> worldAxes{
        Eigen::Vector3d::UnitZ(), Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY()};
    for (const Eigen::Vector3d& worldAxis : worldAxes) {
        const Eigen::Vector3d axis = (objectFromWorld * worldAxis).normalized();
        double lo = 0, hi = 0;  // the mesh's extent along the axis, from the centre of mass
        for (const Eigen::Vector3d& v : mesh.vertices) {
            const double s = (v - r.centreOfMass).dot(axis);
            lo = std::min(lo, s);
            hi = std::max(hi, s);
        }
        for (double f : {0.0, 0.2, -0.2, 0.4, -0.4, 0.6, -0.6}) {
            const double offset = f * (f > 0 ? hi : -lo);
            for (int p = 0; p < 8; ++p)
                out.push_back({axis, offset, 2.0 * std::numbers::pi / 3.0 * p / 8.0});
        }
    }
    return out;
}

}  // namespace

PlacementOutcome searchPlacement(const PlacementRequest& request, const RayPicker& picker,
                                 CollisionWorld& world) {
    PlacementOutcome out;
    Scene s = request.scene;
    s.object.worldFromObject = request.worldFromObject;  // the task frame is the current pose
    grasp::ForceSolution solution;
    for (const Candidate& c : candidates(request, picker.bulletMesh().mesh())) {
        try {
            s.contacts = autoPlaceContacts(picker, request.centreOfMass + c.offset * c.axis, c.axis,
                                           c.phaseRad);
        } catch (const std::exception&) {
            ++out.missed;
            continue;
        }
        ++out.tried;
        try {
            const grasp::GraspTracker tracker(graspSpec(s));
            if (!tracker.initial().feasible) {
                if (out.infeasible++ == 0) out.firstInfeasible = tracker.initial().reason;
                continue;
            }
            grasp::Triple tips;
            for (int j = 0; j < 3; ++j) tips[j] = request.worldFromObject * s.contacts[j].position;
            tracker.update(tips, request.requiredWrench, solution);
            if (!solution.feasible) {
                if (out.infeasible++ == 0)
                    out.firstInfeasible =
                        Text(TG_TEXT("trigrasp::scene", "the grasp fails at the object's pose"));
                continue;
            }
        } catch (const grasp::InputError& e) {
            if (out.infeasible++ == 0) out.firstInfeasible = e.text();
            continue;
        } catch (const std::exception& e) {
            if (out.infeasible++ == 0) out.firstInfeasible = Text(std::string(e.what()));
            continue;
        }
        // Only the fingers' pairs: the object against the table or a box is
        // the same wherever the contacts go.
        const auto& pairs =
            world.query(request.worldFromObject, fingerPoses(s, request.worldFromObject));
        const auto finger = std::find_if(pairs.begin(), pairs.end(), [](const CollisionPair& p) {
            return p.a.kind == BodyKind::Finger || p.b.kind == BodyKind::Finger;
        });
        if (finger != pairs.end()) {
            if (out.colliding++ == 0) out.firstCollision = *finger;
            continue;
        }
        out.contacts = s.contacts;
        return out;
    }
    return out;
}

}  // namespace trigrasp::scene
