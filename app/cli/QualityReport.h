// What trigrasp-cli quality and synthesize share: the object a grasp is
// measured on (scene or bare mesh, its centre of mass, characteristic
// length and weight) and every measure of one grasp as JSON
// (docs/cli.md, "quality").
#pragma once

#include <QJsonObject>
#include <string>

#include "CliOptions.h"
#include "quality/Measure.h"
#include "quality/QualityTypes.h"
#include "scene/MassProperties.h"
#include "scene/MeshLoader.h"
#include "scene/Scene.h"
#include "scenequality/SceneQuality.h"

namespace trigrasp::cli {

struct QualityObject {
    scene::Scene scene;     ///< the scene file's, or a default one around a bare mesh
    std::string scenePath;  ///< empty for a bare mesh
    std::string meshPath;   ///< as loaded (resolved)
    scene::MeshLoadResult loaded;
    scene::MassProperties props;
    quality::Vec3 centerOfMass = quality::Vec3::Zero();  ///< object frame
    double characteristicLength = 0.0;
    double weightNewton = 0.0;
};

QualityObject loadSceneObject(const std::string& scenePath);
QualityObject loadMeshObject(const std::string& meshPath, scene::Units units);

/// What quality::sceneHolding and wrenchGrasp take.
quality::SceneObject measuredObject(const QualityObject& object);
/// The wrench-space input for CONTACTS (object frame) on OBJECT.
quality::WrenchGrasp wrenchGrasp(const QualityObject& object,
                                 const std::array<grasp::Contact, 3>& contacts, double mu,
                                 int edges);
/// The paper's measure and the holding margin for CONTACTS (object frame),
/// with the scene's friction, safety factor, pose, gravity and finger limits.
quality::HoldingQuality holding(const QualityObject& object,
                                const std::array<grasp::Contact, 3>& contacts);

/// --measure NAME (default epsilon_l1); throws BadOption naming the choices.
quality::Measure measureOption(const OptionReader& opt);
/// --edges M (default 8, from 4 to 64).
int edgesOption(const OptionReader& opt);

/// Every measure under its JSON name, with mu, edges, the characteristic
/// length and each contact's first edge tangent (and position and normal
/// when WITHCONTACTS).
QJsonObject measuresJson(const quality::WrenchGrasp& g, const quality::WrenchQuality& q,
                         const quality::HoldingQuality& h, bool withContacts);

}  // namespace trigrasp::cli
