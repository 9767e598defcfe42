// trigrasp-cli synthesize --mesh F | --scene S [--samples N] [--top K]
//     [--measure NAME] [--seed S] [--threads T] [--edges M] [--mu X]
//     [--min-distance D] [--spread D] [--units U] [--write-scene FILE]:
// the best K grasps over the triples of N surface samples, as JSON
// (docs/quality.md, "Synthesis"; docs/cli.md).
#include <QDir>
#include <QFileInfo>
#include <chrono>
#include <cstdio>

#include "CliJson.h"
#include "CliOptions.h"
#include "QualityReport.h"
#include "quality/Synthesis.h"
#include "scene/SceneIO.h"

namespace {

using namespace trigrasp;

constexpr const char* kUsage =
    "Usage: trigrasp-cli synthesize --mesh FILE [--units auto|mm|cm|m|in] | --scene FILE\n"
    "         [--samples N] [--top K] [--measure NAME] [--seed S] [--threads T] [--edges M]\n"
    "         [--mu X] [--min-distance D] [--spread D] [--exhaustive E] [--write-scene FILE]\n"
    "The best K grasps (default 5) over the triples of N surface samples (default 2000,\n"
    "area-weighted, seeded), ranked by NAME (default epsilon_l1), as JSON: every triple\n"
    "when N <= E (default 240), else every triple of E samples spread evenly, refined\n"
    "over all N; --write-scene writes a scene with the best one. See docs/quality.md.\n";

// A path written in a scene is relative to the scene file's folder.
std::string relativeTo(const std::string& scenePath, const std::string& target) {
    const QDir dir = QFileInfo(QString::fromStdString(scenePath)).absoluteDir();
    return dir.relativeFilePath(QFileInfo(QString::fromStdString(target)).absoluteFilePath())
        .toStdString();
}

void writeScene(const cli::QualityObject& object, const quality::SynthesisGrasp& best, double mu,
                const std::string& path) {
    scene::Scene s = object.scene;
    s.contacts = best.grasp.contacts;
    s.friction.mu0 = mu;
    s.object.meshPath = relativeTo(path, object.meshPath);
    if (s.hand && !object.scenePath.empty())
        s.hand->filePath = relativeTo(path, scene::resolveHandPath(object.scene, object.scenePath));
    scene::saveScene(s, path);
}

int run(const QStringList& args) {
    if (args.size() == 1 && (args[0] == "--help" || args[0] == "-h")) {
        std::printf("%s", kUsage);
        return cli::kOk;
    }
    try {
        const cli::OptionReader opt(args,
                                    {"--mesh", "--scene", "--units", "--samples", "--top",
                                     "--measure", "--seed", "--threads", "--edges", "--mu",
                                     "--min-distance", "--spread", "--exhaustive", "--write-scene"},
                                    {});
        if (!opt.positional().isEmpty())
            throw cli::BadOption{"unexpected argument '" + opt.positional()[0].toStdString() + "'"};
        if (opt.has("--mesh") == opt.has("--scene"))
            throw cli::BadOption{"expected one of --mesh FILE or --scene FILE, got " +
                                 std::string(opt.has("--mesh") ? "both" : "neither")};
        if (opt.has("--units") && !opt.has("--mesh"))
            throw cli::BadOption{"--units: only with --mesh (a scene gives its unit scale)"};
        scene::Units units = scene::Units::Auto;
        if (const auto u = opt.text("--units")) {
            const auto parsed = scene::parseUnits(u->toStdString());
            if (!parsed)
                throw cli::BadOption{"--units: expected auto, mm, cm, m or in, got '" +
                                     u->toStdString() + "'"};
            units = *parsed;
        }
        const std::optional<quality::Measure> measure = cli::measureOption(opt);
        const int samples = static_cast<int>(opt.integer("--samples", 2000, 3, 20000));
        const std::uint64_t seed = opt.seed("--seed", 1);
        quality::SynthesisOptions o;
        o.top = static_cast<int>(opt.integer("--top", 5, 1, 1000));
        o.measure = *measure;
        o.threads = static_cast<int>(opt.integer("--threads", 0, 0, 256));
        o.edges = cli::edgesOption(opt);
        o.minDistance = opt.number("--min-distance", 0.0, 0.0, 1e6);
        o.spread = opt.number("--spread", -1.0, 0.0, 1e6);
        o.exhaustiveSamples =
            static_cast<int>(opt.integer("--exhaustive", o.exhaustiveSamples, 3, 20000));

        const auto clock = std::chrono::steady_clock::now();
        const cli::QualityObject object =
            opt.has("--mesh") ? cli::loadMeshObject(opt.text("--mesh")->toStdString(), units)
                              : cli::loadSceneObject(opt.text("--scene")->toStdString());
        const double mu = opt.number("--mu", object.scene.friction.mu0, 0.0, 1e6, true);
        o.mu = mu;
        o.characteristicLength = object.characteristicLength;
        o.centerOfMass = object.centerOfMass;
        o.holding = [&](const quality::WrenchGrasp& g) {
            return quality::holdingValue(cli::holding(object, g.contacts), *measure);
        };
        const auto& mesh = *object.loaded.mesh;
        const auto points = quality::sampleSurface(mesh.vertices, mesh.triangles, samples, seed);
        const quality::SynthesisResult r = quality::synthesize(points, o);
        const double seconds =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - clock).count();

        QJsonArray grasps;
        for (const auto& g : r.grasps) {
            QJsonObject j =
                cli::measuresJson(g.grasp, g.quality, cli::holding(object, g.grasp.contacts), true);
            j["score"] = g.score ? QJsonValue(*g.score) : QJsonValue();
            j["samples"] = QJsonArray{g.samples[0], g.samples[1], g.samples[2]};
            grasps.append(j);
        }
        if (const auto path = opt.text("--write-scene")) {
            if (r.grasps.empty())
                throw cli::BadOption{"--write-scene: no force-closure grasp was found to write"};
            writeScene(object, r.grasps.front(), mu, path->toStdString());
        }
        const QJsonObject out{
            {"measure", quality::measureName(*measure)},
            {"samples", samples},
            {"seed", QString::number(seed)},
            {"edges", o.edges},
            {"mu", mu},
            {"characteristic_length", object.characteristicLength},
            {"triples", static_cast<double>(r.triples)},
            {"bounded", static_cast<double>(r.bounded)},
            {"evaluated", static_cast<double>(r.evaluated)},
            {"searched_samples", r.searchedSamples},
            {"seconds", seconds},
            {"grasps", grasps},
        };
        return cli::printJson(out, "synthesize");
    } catch (const cli::BadOption& e) {
        std::fprintf(stderr, "trigrasp-cli synthesize: %s\n%s", e.why.c_str(), kUsage);
        return cli::kBadInput;
    } catch (const std::exception& e) {
        return cli::reportError("synthesize", e);
    }
}

const cli::CommandRegistration registration{cli::Command{
    "synthesize", "the best grasps over a mesh's surface samples by a quality measure, as JSON",
    run}};

}  // namespace
