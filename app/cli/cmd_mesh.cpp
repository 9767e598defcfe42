// trigrasp-cli mesh FILE [--units auto|mm|cm|m|in]: size, topology and mass
// properties of a mesh as JSON (SI units after scaling; inertia about the
// centre of mass for density 1 kg/m^3; both null for a mesh that encloses no
// volume).
#include <cstdio>

#include "CliJson.h"
#include "scene/MassProperties.h"
#include "scene/MeshLoader.h"
#include "scene/SceneChecks.h"

namespace {

using namespace trigrasp;

using cli::jsonVector;

int usage(const char* why) {
    std::fprintf(stderr,
                 "trigrasp-cli mesh: %s\nUsage: trigrasp-cli mesh FILE [--units auto|mm|cm|m|in]\n",
                 why);
    return cli::kBadInput;
}

int run(const QStringList& args) {
    QString file;
    scene::Units units = scene::Units::Auto;
    for (int i = 0; i < args.size(); ++i) {
        if (args[i] == "--help" || args[i] == "-h") {
            std::printf("Usage: trigrasp-cli mesh FILE [--units auto|mm|cm|m|in]\n");
            return cli::kOk;
        }
        if (args[i] == "--units") {
            if (i + 1 >= args.size())
                return usage("--units: expected auto, mm, cm, m or in, got nothing");
            const auto u = scene::parseUnits(args[++i].toStdString());
            if (!u)
                return usage(
                    qPrintable("--units: expected auto, mm, cm, m or in, got '" + args[i] + "'"));
            units = *u;
        } else if (args[i].startsWith("--")) {
            return usage(qPrintable("unknown option '" + args[i] + "'"));
        } else if (file.isEmpty()) {
            file = args[i];
        } else {
            return usage("expected one mesh file, got several");
        }
    }
    if (file.isEmpty()) return usage("expected a mesh file, got none");
    try {
        const scene::MeshLoadResult r = scene::loadMesh(file.toStdString(), units);
        const scene::MassProperties p = scene::computeMassProperties(*r.mesh);
        QJsonArray inertia, warnings;
        for (int row = 0; row < 3; ++row)
            inertia.append(jsonVector(p.inertiaUnitDensity.row(row).transpose()));
        for (const auto& w : scene::meshWarnings(r, p))
            warnings.append(QString::fromStdString(w.english()));
        const QJsonObject out{
            {"file", file},
            {"triangles", static_cast<qint64>(r.mesh->triangles.size())},
            {"vertices", static_cast<qint64>(r.mesh->vertices.size())},
            {"bounds", QJsonObject{{"min", jsonVector(r.mesh->boundsMin)},
                                   {"max", jsonVector(r.mesh->boundsMax)}}},
            {"watertight", r.mesh->watertight},
            {"volume", p.volume},
            {"center_of_mass",
             p.enclosesVolume ? QJsonValue(jsonVector(p.centerOfMass)) : QJsonValue()},
            {"inertia_unit_density", p.enclosesVolume
                                         ? QJsonValue(inertia)
                                         : QJsonValue()},  // m^5: times the density gives kg m^2
            {"units", QString::fromStdString(
                          r.units == scene::Units::Auto ? "custom" : scene::unitName(r.units))},
            {"units_guessed", r.unitsGuessed},
            {"scale", r.scale},
            {"warnings", warnings}};
        return cli::printJson(out, "mesh");
    } catch (const std::exception& e) {
        return cli::reportError("mesh", e);
    }
}

const cli::CommandRegistration registration{
    cli::Command{"mesh", "mesh statistics and mass properties of a mesh file as JSON", run}};

}  // namespace
