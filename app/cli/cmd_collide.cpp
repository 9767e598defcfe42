// trigrasp-cli collide --scene FILE: the colliding pairs of a scene (object
// at its pose, fingers on their contacts) as JSON, with the warnings about
// the mesh and the contacts (off the surface, normals out of the object).
#include <cstdio>

#include "CliJson.h"
#include "scene/CollisionWorld.h"
#include "scene/SceneChecks.h"
#include "scene/SceneIO.h"

namespace {

using namespace trigrasp;

constexpr const char* kUsage = "Usage: trigrasp-cli collide --scene FILE\n";

using cli::jsonVector;

int run(const QStringList& args) {
    if (args.size() == 1 && (args[0] == "--help" || args[0] == "-h")) {
        std::printf("%s", kUsage);
        return cli::kOk;
    }
    if (args.size() != 2 || args[0] != "--scene") {
        std::fprintf(stderr, "trigrasp-cli collide: expected --scene FILE, got '%s'\n%s",
                     qPrintable(args.join(' ')), kUsage);
        return cli::kBadInput;
    }
    try {
        const std::string path = args[1].toStdString();
        const scene::Scene s = scene::loadScene(path);
        const auto loaded = scene::loadSceneMesh(s, path);
        const auto bullet = std::make_shared<scene::BulletMesh>(loaded.mesh);
        scene::CollisionWorld world(bullet, s.environment, s.fingers);
        const auto& pairs =
            world.query(s.object.worldFromObject, scene::fingerPoses(s, s.object.worldFromObject));
        QJsonArray list;
        for (const auto& p : pairs)
            list.append(QJsonObject{{"a", QString::fromStdString(scene::describe(p.a))},
                                    {"b", QString::fromStdString(scene::describe(p.b))},
                                    {"depth", p.depth},
                                    {"point", jsonVector(p.pointWorld)}});
        QJsonArray warnings;
        for (const auto& w : loaded.warnings)
            warnings.append(QString::fromStdString("object.mesh: " + w.english()));
        for (const auto& w : scene::checkContacts(s, *bullet))
            warnings.append(QString::fromStdString(w.english()));
        const QJsonObject out{
            {"colliding", !pairs.empty()}, {"pairs", list}, {"warnings", warnings}};
        return cli::printJson(out, "collide");
    } catch (const std::exception& e) {
        return cli::reportError("collide", e);
    }
}

const cli::CommandRegistration registration{cli::Command{
    "collide", "colliding pairs of a scene (object, table, boxes, fingers) as JSON", run}};

}  // namespace
