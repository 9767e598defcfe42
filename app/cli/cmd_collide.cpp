// trigrasp-cli collide --scene FILE: the colliding pairs of a scene (object
// at its pose, fingers on their contacts) as JSON.
#include "Command.h"

#include "scene/CollisionWorld.h"
#include "scene/MeshLoader.h"
#include "scene/SceneIO.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <cstdio>

namespace {

using namespace trigrasp;

constexpr const char* kUsage = "Usage: trigrasp-cli collide --scene FILE\n";

QJsonArray vec(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

int run(const QStringList& args) {
    if (args.size() == 1 && (args[0] == "--help" || args[0] == "-h")) {
        std::printf("%s", kUsage);
        return cli::kOk;
    }
    if (args.size() != 2 || args[0] != "--scene") {
        std::fprintf(stderr, "trigrasp-cli collide: expected --scene FILE, got '%s'\n%s", qPrintable(args.join(' ')),
                     kUsage);
        return cli::kBadInput;
    }
    try {
        const std::string path = args[1].toStdString();
        const scene::Scene s = scene::loadScene(path);
        const auto loaded = scene::loadMesh(scene::resolveMeshPath(s, path), s.object.unitScale);
        scene::CollisionWorld world(std::make_shared<scene::BulletMesh>(loaded.mesh), s.environment, s.fingers);
        const auto& pairs = world.query(s.object.worldFromObject, scene::fingerPoses(s, s.object.worldFromObject));
        QJsonArray list;
        for (const auto& p : pairs)
            list.append(QJsonObject{{"a", QString::fromStdString(scene::describe(p.a))},
                                    {"b", QString::fromStdString(scene::describe(p.b))},
                                    {"depth", p.depth},
                                    {"point", vec(p.pointWorld)}});
        const QJsonObject out{{"colliding", !pairs.empty()}, {"pairs", list}};
        std::printf("%s", QJsonDocument(out).toJson(QJsonDocument::Indented).constData());
        return cli::kOk;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "trigrasp-cli collide: %s\n", e.what());
        return cli::kBadInput;
    }
}

const cli::CommandRegistration registration{
    cli::Command{"collide", "colliding pairs of a scene (object, table, boxes, fingers) as JSON", run}};

}  // namespace
