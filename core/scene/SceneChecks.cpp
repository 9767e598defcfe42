#include "scene/SceneChecks.h"

#include <charconv>
#include <cmath>
#include <limits>
#include <numbers>

#include "scene/Distance.h"

namespace trigrasp::scene {
namespace {

/// Two significant digits ("0.69", "0.0014", "1.5e-05"), whole numbers from 10 on ("120"):
/// a size in a warning, not a value to read back.
std::string twoDigits(double v) {
    char buf[32];
    const auto r = std::abs(v) >= 10
                       ? std::to_chars(buf, buf + sizeof buf, v, std::chars_format::fixed, 0)
                       : std::to_chars(buf, buf + sizeof buf, v, std::chars_format::general, 2);
    return std::string(buf, r.ptr);
}

std::string degrees(double rad) {
    return std::to_string(static_cast<long>(std::lround(rad * 180.0 / std::numbers::pi)));
}

}  // namespace

std::vector<Text> meshWarnings(const MeshLoadResult& load, const MassProperties& props) {
    std::vector<Text> w = load.warnings;
    const bool toldWhy = !load.report.watertight();
    const std::string notClosed = notClosedWarning().english();
    for (const auto& p : props.warnings)
        if (!(toldWhy && p.english() == notClosed)) w.push_back(p);
    return w;
}

std::vector<Text> checkContacts(const Scene& scene, const BulletMesh& bullet,
                                const ContactCheckSettings& settings) {
    const TriangleMesh& mesh = bullet.mesh();
    const MeshTree& tree = bullet.tree();
    const double size = mesh.diagonal(), allowed = settings.maxDistanceFraction * size;
    std::vector<Text> warnings;
    for (int i = 0; i < 3; ++i) {
        // The finger as the window numbers it, and the scene file's path.
        const std::string finger = std::to_string(i + 1),
                          field = "contacts[" + std::to_string(i) + "]";
        const Eigen::Vector3d p = scene.contacts[i].position;
        Eigen::Vector3d onSegment, onTriangle;
        const double distance = tree.nearestToSegment(p, p, onSegment, onTriangle);
        if (distance > allowed) {
            warnings.emplace_back(TG_TEXT("trigrasp::scene",
                                          "finger %1 (%2.position): expected a point on the "
                                          "surface (within %3 m, %4% of the "
                                          "object's size), got one %5 m from it"),
                                  std::vector<Text>{finger, field, twoDigits(allowed),
                                                    twoDigits(100 * settings.maxDistanceFraction),
                                                    twoDigits(distance)});
            continue;
        }
        if (!mesh.watertight) continue;
        // The triangles at the nearest distance (to rounding: an edge or a
        // corner has several); the normal is judged against the closest of them.
        const Eigen::Vector3d n = scene.contacts[i].normalInward.normalized();
        const double reach = distance + 1e-9 * size;
        double bestCos = -std::numeric_limits<double>::infinity();
        tree.forEachNearSegment(p, p, reach, [&](const MeshTree::Tri& t) {
            if ((geom::closestOnTriangle(p, t.a, t.b, t.c) - p).norm() > reach) return;
            bestCos = std::max(bestCos, n.dot(-mesh.faceNormal(t.index)));
        });
        if (!std::isfinite(bestCos)) continue;
        const double angle = std::acos(std::clamp(bestCos, -1.0, 1.0));
        if (angle > std::numbers::pi / 2)
            warnings.emplace_back(TG_TEXT("trigrasp::scene",
                                          "finger %1 (%2.normal): expected a normal pointing into "
                                          "the object, got one pointing "
                                          "out of it (%3 degrees from the surface normal)"),
                                  std::vector<Text>{finger, field, degrees(angle)});
        else if (angle > settings.maxNormalAngleDeg * std::numbers::pi / 180.0)
            warnings.emplace_back(
                TG_TEXT("trigrasp::scene",
                        "finger %1 (%2.normal): expected a normal within %3 degrees of the surface "
                        "normal, got "
                        "one %4 degrees from it"),
                std::vector<Text>{finger, field, twoDigits(settings.maxNormalAngleDeg),
                                  degrees(angle)});
    }
    return warnings;
}

}  // namespace trigrasp::scene
