// trigrasp-cli pick --mesh FILE [--units auto|mm|cm|m|in] --origin X Y Z
//                   --direction X Y Z [--smooth [--crease DEG]]: the first
// surface point along a ray (object frame, metres) with the inward normal, as
// JSON; --smooth interpolates normals keeping creases sharper than DEG.
#include <cmath>
#include <cstdio>
#include <optional>

#include "CliJson.h"
#include "scene/MeshLoader.h"
#include "scene/RayPicker.h"

namespace {

using namespace trigrasp;

constexpr const char* kUsage =
    "Usage: trigrasp-cli pick --mesh FILE [--units auto|mm|cm|m|in] --origin X Y Z --direction X Y "
    "Z\n"
    "                        [--smooth [--crease DEG]]   (DEG 0..180, default 30)\n";

using cli::jsonVector;

struct BadInput {
    std::string why;
};

Eigen::Vector3d three(const QStringList& args, int& i) {
    const QString name = args[i];
    if (i + 3 >= args.size()) throw BadInput{name.toStdString() + ": expected three numbers X Y Z"};
    Eigen::Vector3d v;
    for (int k = 0; k < 3; ++k) {
        bool ok = false;
        v[k] = args[++i].toDouble(&ok);
        if (!ok || !std::isfinite(v[k]))
            throw BadInput{name.toStdString() + ": expected a finite number, got '" +
                           args[i].toStdString() + "'"};
    }
    return v;
}

int run(const QStringList& args) {
    try {
        QString file;
        scene::Units units = scene::Units::Auto;
        std::optional<Eigen::Vector3d> origin, direction;
        scene::NormalMode mode = scene::NormalMode::Flat;
        std::optional<double> crease;
        for (int i = 0; i < args.size(); ++i) {
            const QString& a = args[i];
            if (a == "--help" || a == "-h") {
                std::printf("%s", kUsage);
                return cli::kOk;
            }
            if (a == "--mesh" && i + 1 < args.size())
                file = args[++i];
            else if (a == "--units" && i + 1 < args.size()) {
                const auto u = scene::parseUnits(args[++i].toStdString());
                if (!u)
                    throw BadInput{"--units: expected auto, mm, cm, m or in, got '" +
                                   args[i].toStdString() + "'"};
                units = *u;
            } else if (a == "--origin")
                origin = three(args, i);
            else if (a == "--direction")
                direction = three(args, i);
            else if (a == "--smooth")
                mode = scene::NormalMode::Smooth;
            else if (a == "--crease") {
                bool ok = false;
                const double deg = i + 1 < args.size() ? args[i + 1].toDouble(&ok) : 0.0;
                if (!ok || !scene::validCreaseAngle(deg))
                    throw BadInput{"--crease: expected an angle from 0 to 180 degrees, got " +
                                   (i + 1 < args.size() ? "'" + args[i + 1].toStdString() + "'"
                                                        : std::string("none"))};
                crease = deg;
                ++i;
            } else
                throw BadInput{"unexpected argument '" + a.toStdString() + "'"};
        }
        if (file.isEmpty()) throw BadInput{"--mesh: expected a mesh file, got none"};
        if (!origin) throw BadInput{"--origin: expected three numbers X Y Z, got none"};
        if (!direction) throw BadInput{"--direction: expected three numbers X Y Z, got none"};
        if (crease && mode != scene::NormalMode::Smooth)
            throw BadInput{"--crease: applies to smooth normals, expected --smooth as well"};
        if (direction->norm() == 0.0)
            throw BadInput{"--direction: expected a non-zero vector, got 0 0 0"};
        const auto loaded = scene::loadMesh(file.toStdString(), units);
        const scene::RayPicker picker(std::make_shared<scene::BulletMesh>(loaded.mesh));
        const auto hit =
            picker.pick(*origin, *direction, mode, crease.value_or(scene::kDefaultCreaseDeg));
        QJsonObject out{{"hit", hit.has_value()}};
        if (hit) {
            out["position"] = jsonVector(hit->position);
            out["normal"] = jsonVector(hit->normalInward);
            out["triangle"] = static_cast<qint64>(hit->triangle);
            out["distance"] = hit->distance;
        }
        return cli::printJson(out, "pick");
    } catch (const BadInput& e) {
        std::fprintf(stderr, "trigrasp-cli pick: %s\n%s", e.why.c_str(), kUsage);
    } catch (const std::exception& e) {
        return cli::reportError("pick", e);
    }
    return cli::kBadInput;
}

const cli::CommandRegistration registration{
    cli::Command{"pick", "first surface point and inward normal along a ray, as JSON", run}};

}  // namespace
