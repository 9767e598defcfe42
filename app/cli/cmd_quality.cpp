// trigrasp-cli quality SCENE [--measure NAME] [--edges M]
//                            [--robust N --dmu X --dpos Y --seed S]:
// every grasp-quality measure of the scene's contacts as JSON
// (docs/quality.md, docs/cli.md).
#include <cstdio>

#include "CliJson.h"
#include "CliOptions.h"
#include "QualityReport.h"
#include "quality/Measure.h"
#include "quality/RobustQuality.h"
#include "quality/WrenchSpace.h"
#include "scene/MeshTree.h"
#include "scenequality/SceneQuality.h"

namespace {

using namespace trigrasp;

constexpr const char* kUsage =
    "Usage: trigrasp-cli quality SCENE [--measure NAME] [--edges M]\n"
    "                            [--robust N [--dmu X] [--dpos Y] [--seed S]]\n"
    "Every grasp-quality measure of the scene's contacts as JSON; with --robust, the\n"
    "probability of force closure and the mean and 5 % quantile of --measure (default\n"
    "epsilon_l1) over N grasps with friction mu0 +- X and contacts moved up to Y metres\n"
    "on the surface. M from 4 to 64 (default 8). See docs/quality.md.\n";

int run(const QStringList& args) {
    if (args.size() == 1 && (args[0] == "--help" || args[0] == "-h")) {
        std::printf("%s", kUsage);
        return cli::kOk;
    }
    try {
        const cli::OptionReader opt(
            args, {"--measure", "--edges", "--robust", "--dmu", "--dpos", "--seed"}, {});
        if (opt.positional().size() != 1)
            throw cli::BadOption{"expected one scene file, got " +
                                 std::to_string(opt.positional().size()) + " arguments"};
        const std::optional<quality::Measure> measure = cli::measureOption(opt);
        const int edges = cli::edgesOption(opt);
        if (!opt.has("--robust") && (opt.has("--dmu") || opt.has("--dpos") || opt.has("--seed")))
            throw cli::BadOption{"--dmu, --dpos and --seed: only with --robust N"};
        const cli::QualityObject object = cli::loadSceneObject(opt.positional()[0].toStdString());
        const auto& contacts = object.scene.contacts;
        const double mu = object.scene.friction.mu0;
        const quality::WrenchGrasp g = cli::wrenchGrasp(object, contacts, mu, edges);
        quality::WrenchSpace space;
        const quality::WrenchQuality q = space.evaluate(g);
        QJsonObject out = cli::measuresJson(g, q, cli::holding(object, contacts), true);
        out["measure"] = quality::measureName(*measure);
        if (opt.has("--robust")) {
            quality::RobustOptions r;
            r.samples = static_cast<int>(opt.integer("--robust", 100, 1, 1000000));
            r.dmu = opt.number("--dmu", 0.0, 0.0, mu);
            r.dpos = opt.number("--dpos", 0.0, 0.0, 1e6);
            r.seed = opt.seed("--seed", 1);
            const quality::RobustResult res = quality::sceneRobustQuality(
                cli::measuredObject(object), std::make_shared<scene::MeshTree>(*object.loaded.mesh),
                contacts, *measure, r, edges);
            out["robust"] = QJsonObject{
                {"measure", quality::measureName(*measure)},
                {"samples", res.samples},
                {"dmu", r.dmu},
                {"dpos", r.dpos},
                {"seed", QString::number(r.seed)},
                {"force_closure_probability", res.forceClosureProbability},
                {"defined", res.defined},
                {"mean", res.mean},
                {"quantile_05", res.quantile05},
            };
        }
        return cli::printJson(out, "quality");
    } catch (const cli::BadOption& e) {
        std::fprintf(stderr, "trigrasp-cli quality: %s\n%s", e.why.c_str(), kUsage);
        return cli::kBadInput;
    } catch (const std::exception& e) {
        return cli::reportError("quality", e);
    }
}

const cli::CommandRegistration registration{
    cli::Command{"quality", "every grasp-quality measure of a scene's contacts, as JSON", run}};

}  // namespace
