#include "QualityReport.h"

#include <QJsonArray>
#include <cmath>

#include "CliJson.h"
#include "scene/SceneIO.h"
#include "scenequality/SceneQuality.h"

namespace trigrasp::cli {

namespace {

void finish(QualityObject& o) {
    o.props = scene::computeMassProperties(*o.loaded.mesh);
    const quality::SceneObject measured = quality::sceneObject(o.scene, *o.loaded.mesh, o.props);
    o.centerOfMass = measured.centerOfMass;
    o.characteristicLength = measured.characteristicLength;
    o.weightNewton = measured.weightNewton;
}

QJsonValue orNull(const std::optional<double>& v) {
    return v && std::isfinite(*v) ? QJsonValue(*v) : QJsonValue(QJsonValue::Null);
}

}  // namespace

quality::Measure measureOption(const OptionReader& opt) {
    const std::string name = opt.text("--measure").value_or("epsilon_l1").toStdString();
    const auto measure = quality::parseMeasure(name);
    if (!measure)
        throw BadOption{"--measure: expected one of " + quality::measureNames() + ", got '" + name +
                        "'"};
    return *measure;
}

int edgesOption(const OptionReader& opt) {
    return static_cast<int>(
        opt.integer("--edges", quality::kDefaultEdges, quality::kMinEdges, quality::kMaxEdges));
}

QualityObject loadSceneObject(const std::string& scenePath) {
    QualityObject o;
    o.scene = scene::loadScene(scenePath);
    o.scenePath = scenePath;
    o.meshPath = scene::resolveMeshPath(o.scene, scenePath);
    o.loaded = scene::loadSceneMesh(o.scene, scenePath);
    finish(o);
    return o;
}

QualityObject loadMeshObject(const std::string& meshPath, scene::Units units) {
    QualityObject o;
    o.meshPath = meshPath;
    o.loaded = scene::loadMesh(meshPath, units);
    o.scene.object.meshPath = meshPath;
    o.scene.object.unitScale = o.loaded.scale;
    finish(o);
    return o;
}

quality::SceneObject measuredObject(const QualityObject& object) {
    return {object.scene, object.centerOfMass, object.characteristicLength, object.weightNewton};
}

quality::WrenchGrasp wrenchGrasp(const QualityObject& object,
                                 const std::array<grasp::Contact, 3>& contacts, double mu,
                                 int edges) {
    return quality::wrenchGrasp(measuredObject(object), contacts, mu, edges);
}

quality::HoldingQuality holding(const QualityObject& object,
                                const std::array<grasp::Contact, 3>& contacts) {
    return quality::sceneHolding(measuredObject(object), contacts);
}

QJsonObject measuresJson(const quality::WrenchGrasp& g, const quality::WrenchQuality& q,
                         const quality::HoldingQuality& h, bool withContacts) {
    QJsonArray contacts;
    for (int i = 0; i < 3; ++i) {
        QJsonObject c{{"first_edge_tangent", jsonVector(q.firstEdgeTangent[i])}};
        if (withContacts) {
            c["position"] = jsonVector(g.contacts[i].position);
            c["normal"] = jsonVector(g.contacts[i].normalInward.normalized());
        }
        contacts.append(c);
    }
    return QJsonObject{
        {"epsilon_l1", q.epsilonL1},
        {"epsilon_linf", q.epsilonLinf},
        {"gws_volume", q.gwsVolume},
        {"sigma_min", q.sigmaMin},
        {"isotropy", q.isotropy},
        {"force_closure", q.forceClosure},
        {"characteristic_length", g.characteristicLength},
        {"mu", g.mu},
        {"edges", g.edges},
        {"holding_feasible", h.feasible},
        {"k_star_per_weight", h.feasible ? QJsonValue(h.kPerWeight) : QJsonValue()},
        {"max_force_per_weight", h.feasible ? QJsonValue(h.maxForcePerWeight) : QJsonValue()},
        {"holding_margin", orNull(h.feasible ? h.margin : std::nullopt)},
        {"contacts", contacts},
    };
}

}  // namespace trigrasp::cli
