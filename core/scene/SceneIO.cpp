#include "scene/SceneIO.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QSaveFile>
#include <algorithm>
#include <cmath>

#include "json/JsonDocument.h"
#include "json/JsonFields.h"

namespace trigrasp::scene {
namespace {

constexpr const char* kFormat = "trigrasp.scene/1";

std::string quoted(const std::string& text) { return "\"" + text + "\""; }

using grasp::formatNumber;
using grasp::formatVector;
using json::array;
using json::arrayOf;
using json::boolean;
using json::describe;
using json::element;
using json::fail;
using json::member;
using json::number;
using json::object;
using json::onlyKeys;
using json::positive;
using json::vec3;

QJsonArray toJson(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

/// The rotation [x, y, z, angle_rad] as written gives exactly this matrix.
Eigen::Matrix3d rotationOf(const Eigen::Vector4d& axisAngle) {
    return Eigen::AngleAxisd(axisAngle[3], axisAngle.head<3>().normalized()).toRotationMatrix();
}

/// Reads a pose; WRITTEN receives the rotation's four numbers as they came.
Eigen::Isometry3d pose(const QJsonValue& v, const std::string& field,
                       std::optional<Eigen::Vector4d>& written) {
    Eigen::Isometry3d p = Eigen::Isometry3d::Identity();
    written.reset();
    if (v.isUndefined()) return p;
    const QJsonObject o = object(v, field);
    onlyKeys(o, field, {"position", "rotation_axis_angle"});
    if (o.contains("position")) p.translation() = vec3(o["position"], field + ".position");
    if (o.contains("rotation_axis_angle")) {
        const std::string f = field + ".rotation_axis_angle";
        if (!o["rotation_axis_angle"].isArray() || o["rotation_axis_angle"].toArray().size() != 4)
            fail(f, Text(TG_TEXT("trigrasp::scene", "expected [x, y, z, angle_rad], got %1"),
                         {describe(o["rotation_axis_angle"])}));
        const QJsonArray a = o["rotation_axis_angle"].toArray();
        const Eigen::Vector3d axis(number(a[0], f + "[0]"), number(a[1], f + "[1]"),
                                   number(a[2], f + "[2]"));
        if (axis.norm() == 0.0)
            fail(f, Text(TG_TEXT("trigrasp::scene", "expected a non-zero axis, got %1"),
                         {formatVector(axis)}));
        written = Eigen::Vector4d(axis.x(), axis.y(), axis.z(), number(a[3], f + "[3]"));
        p.linear() = rotationOf(*written);
    }
    return p;
}

/// The rotation as it was read while the pose still has exactly that
/// rotation (not edited since), else Eigen's axis-angle of the matrix.
QJsonObject poseJson(const Eigen::Isometry3d& p, const std::optional<Eigen::Vector4d>& written) {
    QJsonArray rotation;
    if (written && rotationOf(*written) == p.linear()) {
        for (int i = 0; i < 4; ++i) rotation.append((*written)[i]);
    } else {
        const Eigen::AngleAxisd aa(p.linear());
        rotation = QJsonArray{aa.axis().x(), aa.axis().y(), aa.axis().z(), aa.angle()};
    }
    return {{"position", toJson(p.translation())}, {"rotation_axis_angle", rotation}};
}

}  // namespace

namespace {

/// The document's top level: an object, said in the scene's words.
QJsonObject sceneRoot(const QByteArray& bytes, const std::string& sourceName) {
    if (bytes.trimmed().isEmpty())
        fail(sourceName,
             Text(TG_TEXT("trigrasp::scene", "expected a scene document (a JSON object), got %1"),
                  {bytes.isEmpty() ? Text(TG_TEXT("trigrasp::scene", "an empty file"))
                                   : Text(TG_TEXT("trigrasp::scene", "only white space"))}));
    QJsonDocument doc;
    try {
        doc = json::parseDocument(json::withoutByteOrderMark(bytes));
    } catch (const json::JsonError& e) {
        if (!e.field().empty()) throw;
        fail(sourceName, e.problem());  // a syntax error, with its line and column
    }
    if (!doc.isObject())
        fail(sourceName, Text(TG_TEXT("trigrasp::scene",
                                      "expected a JSON object at the top level, got an array")));
    return doc.object();
}

Scene readScene(const QByteArray& bytes, const std::string& sourceName) {
    const QJsonObject root = sceneRoot(bytes, sourceName);
    const QString format = root["format"].toString();
    if (format != kFormat) {
        bool numeric = false;
        const int version =
            format.startsWith("trigrasp.scene/") ? format.mid(15).toInt(&numeric) : 0;
        if (numeric && version > 1)
            fail(
                "format",
                Text(TG_TEXT("trigrasp::scene",
                             "the file is %1, written by a newer TriGrasp; this one reads %2 only"),
                     {quoted(format.toStdString()), quoted(kFormat)}));
        fail("format", Text(TG_TEXT("trigrasp::scene", "expected %1, got %2"),
                            {quoted(kFormat), describe(root["format"])}));
    }
    onlyKeys(root, {},
             {"format", "object", "contacts", "friction", "fingers", "external_wrench",
              "environment", "camera", "hand"});
    Scene s;
    const QJsonObject obj = object(root["object"], "object");
    onlyKeys(obj, "object",
             {"mesh", "unit_scale", "pose", "mass_kg", "density_kg_m3", "center_of_mass"});
    if (!obj["mesh"].isString())
        fail("object.mesh", Text(TG_TEXT("trigrasp::scene", "expected a file path, got %1"),
                                 {describe(obj["mesh"])}));
    s.object.meshPath = obj["mesh"].toString().toStdString();
    if (obj.contains("unit_scale"))
        s.object.unitScale = number(obj["unit_scale"], "object.unit_scale");
    if (!(s.object.unitScale > 0))
        fail("object.unit_scale",
             Text(TG_TEXT("trigrasp::scene", "expected a positive scale, got %1"),
                  {formatNumber(s.object.unitScale)}));
    s.object.worldFromObject = pose(obj["pose"], "object.pose", s.object.rotationAsWritten);
    if (obj.contains("mass_kg")) s.object.massKg = positive(obj["mass_kg"], "object.mass_kg");
    if (obj.contains("density_kg_m3"))
        s.object.densityKgPerM3 = positive(obj["density_kg_m3"], "object.density_kg_m3");
    if (obj.contains("center_of_mass"))
        s.object.centerOfMassOverride = vec3(obj["center_of_mass"], "object.center_of_mass");
    if (obj.contains("crease_angle_deg")) {
        const double deg = number(obj["crease_angle_deg"], "object.crease_angle_deg");
        if (!validCreaseAngle(deg))
            fail("object.crease_angle_deg",
                 Text(TG_TEXT("trigrasp::scene", "expected an angle from 0 to 180 degrees, got %1"),
                      {formatNumber(deg)}));
        s.object.creaseAngleDeg = deg;
    }

    const QJsonArray cv = arrayOf(root["contacts"], "contacts", 3,
                                  Text(TG_TEXT("trigrasp::scene", "an array of 3 contacts")));
    for (int i = 0; i < 3; ++i) {
        const std::string f = element("contacts", i);
        const QJsonObject c = object(cv[i], f);
        onlyKeys(c, f, {"position", "normal"});
        s.contacts[i].position = vec3(c["position"], f + ".position");
        s.contacts[i].normalInward = vec3(c["normal"], f + ".normal");
        if (s.contacts[i].normalInward.norm() == 0.0)
            fail(f + ".normal",
                 Text(TG_TEXT("trigrasp::scene", "expected a non-zero normal, got %1"),
                      {formatVector(s.contacts[i].normalInward)}));
        // Unit to rounding already: keep the written digits, so a save/load round trip is exact.
        if (std::abs(s.contacts[i].normalInward.norm() - 1.0) > 1e-12)
            s.contacts[i].normalInward.normalize();
    }
    const QJsonObject fr = object(root["friction"], "friction");
    onlyKeys(fr, "friction", {"mu0", "safety_factor"});
    s.friction.mu0 = positive(fr["mu0"], "friction.mu0");
    s.friction.safetyFactor = number(fr["safety_factor"], "friction.safety_factor");
    if (!(s.friction.safetyFactor > 0 && s.friction.safetyFactor < 1))
        fail("friction.safety_factor",
             Text(TG_TEXT("trigrasp::scene", "expected a number strictly between 0 and 1, got %1"),
                  {formatNumber(s.friction.safetyFactor)}));

    if (root.contains("fingers")) {
        const QJsonArray fa = array(root["fingers"], "fingers", 3);
        for (int i = 0; i < 3; ++i) {
            const std::string f = "fingers[" + std::to_string(i) + "]";
            const QJsonObject o = object(fa[i], f);
            onlyKeys(o, f, {"capsule_radius", "capsule_length", "max_force"});
            if (o.contains("capsule_radius"))
                s.fingers[i].capsuleRadius = positive(o["capsule_radius"], f + ".capsule_radius");
            if (o.contains("capsule_length"))
                s.fingers[i].capsuleLength = positive(o["capsule_length"], f + ".capsule_length");
            if (o.contains("max_force"))
                s.fingers[i].maxForceNewton = positive(o["max_force"], f + ".max_force");
            if (s.fingers[i].capsuleLength < 2 * s.fingers[i].capsuleRadius)
                //: capsule_radius is a field name of the scene file.
                fail(f + ".capsule_length",
                     Text(TG_TEXT("trigrasp::scene",
                                  "expected at least twice capsule_radius, %1, got %2 (radius %3)"),
                          {formatNumber(2 * s.fingers[i].capsuleRadius),
                           formatNumber(s.fingers[i].capsuleLength),
                           formatNumber(s.fingers[i].capsuleRadius)}));
        }
    }
    if (root.contains("external_wrench")) {
        const QJsonArray w =
            array(root["external_wrench"], "external_wrench", 6);  // [Fx, Fy, Fz, Mx, My, Mz]
        for (int i = 0; i < 6; ++i)
            s.externalWrench[i] = number(w[i], "external_wrench[" + std::to_string(i) + "]");
    }
    if (root.contains("environment")) {
        const QJsonObject e = object(root["environment"], "environment");
        onlyKeys(e, "environment", {"table", "table_height", "gravity", "boxes"});
        if (e.contains("table")) s.environment.hasTable = boolean(e["table"], "environment.table");
        if (e.contains("table_height"))
            s.environment.tableHeight = number(e["table_height"], "environment.table_height");
        if (e.contains("gravity"))
            s.environment.gravity = vec3(e["gravity"], "environment.gravity");
        const QJsonArray boxes =
            e.contains("boxes") ? array(e["boxes"], "environment.boxes", -1) : QJsonArray();
        for (int i = 0; i < boxes.size(); ++i) {
            const std::string f = "environment.boxes[" + std::to_string(i) + "]";
            const QJsonObject b = object(boxes[i], f);
            onlyKeys(b, f, {"pose", "half_extents"});
            BoxDesc box;
            box.worldFromBox = pose(b["pose"], f + ".pose", box.rotationAsWritten);
            box.halfExtents = vec3(b["half_extents"], f + ".half_extents");
            if (!(box.halfExtents.minCoeff() > 0))
                fail(f + ".half_extents",
                     Text(TG_TEXT("trigrasp::scene", "expected three positive numbers, got %1"),
                          {formatVector(box.halfExtents)}));
            s.environment.boxes.push_back(box);
        }
    }
    if (root.contains("camera")) {
        const QJsonObject c = object(root["camera"], "camera");
        onlyKeys(c, "camera", {"target", "distance", "yaw_deg", "pitch_deg"});
        s.camera.given = true;
        if (c.contains("target")) s.camera.target = vec3(c["target"], "camera.target");
        if (c.contains("distance")) s.camera.distance = positive(c["distance"], "camera.distance");
        if (c.contains("yaw_deg")) s.camera.yawDeg = number(c["yaw_deg"], "camera.yaw_deg");
        if (c.contains("pitch_deg")) s.camera.pitchDeg = number(c["pitch_deg"], "camera.pitch_deg");
    }
    if (root.contains("hand")) {
        const QJsonObject h = object(root["hand"], "hand");
        onlyKeys(h, "hand", {"file", "pose"});
        if (!h["file"].isString() || h["file"].toString().isEmpty())
            fail("hand.file", Text(TG_TEXT("trigrasp::scene", "expected a file path, got %1"),
                                   {describe(h["file"])}));
        HandRef hand;
        hand.filePath = h["file"].toString().toStdString();
        hand.worldFromHand = pose(h["pose"], "hand.pose", hand.rotationAsWritten);
        s.hand = hand;
    }
    return s;
}

}  // namespace

Scene parseScene(const std::string& jsonText, const std::string& sourceName) {
    try {
        return readScene(QByteArray::fromStdString(jsonText), sourceName);
    } catch (const json::JsonError& e) {
        throw SceneError(e.text());
    }
}

Scene loadScene(const std::string& path) {
    QFile f(QString::fromStdString(path));
    if (!f.open(QIODevice::ReadOnly))
        //: %2 is the system's reason.
        throw SceneError(Text(TG_TEXT("trigrasp::scene", "cannot open scene '%1': %2"),
                              {path, f.errorString().toStdString()}));
    return parseScene(f.readAll().toStdString(), path);
}

std::string serializeScene(const Scene& s) {
    QJsonObject obj{{"mesh", QString::fromStdString(s.object.meshPath)},
                    {"unit_scale", s.object.unitScale},
                    {"pose", poseJson(s.object.worldFromObject, s.object.rotationAsWritten)}};
    if (s.object.massKg) obj["mass_kg"] = *s.object.massKg;
    if (s.object.densityKgPerM3) obj["density_kg_m3"] = *s.object.densityKgPerM3;
    if (s.object.centerOfMassOverride)
        obj["center_of_mass"] = toJson(*s.object.centerOfMassOverride);
    if (s.object.creaseAngleDeg) obj["crease_angle_deg"] = *s.object.creaseAngleDeg;
    QJsonArray contacts, fingers, boxes, wrench;
    for (const auto& c : s.contacts)
        contacts.append(
            QJsonObject{{"position", toJson(c.position)}, {"normal", toJson(c.normalInward)}});
    for (const auto& f : s.fingers) {
        QJsonObject o{{"capsule_radius", f.capsuleRadius}, {"capsule_length", f.capsuleLength}};
        if (f.maxForceNewton) o["max_force"] = *f.maxForceNewton;
        fingers.append(o);
    }
    for (const auto& b : s.environment.boxes)
        boxes.append(QJsonObject{{"pose", poseJson(b.worldFromBox, b.rotationAsWritten)},
                                 {"half_extents", toJson(b.halfExtents)}});
    for (int i = 0; i < 6; ++i) wrench.append(s.externalWrench[i]);
    QJsonObject root{{"format", kFormat},
                     {"object", obj},
                     {"contacts", contacts},
                     {"friction", QJsonObject{{"mu0", s.friction.mu0},
                                              {"safety_factor", s.friction.safetyFactor}}},
                     {"fingers", fingers},
                     {"external_wrench", wrench},
                     {"environment", QJsonObject{{"table", s.environment.hasTable},
                                                 {"table_height", s.environment.tableHeight},
                                                 {"gravity", toJson(s.environment.gravity)},
                                                 {"boxes", boxes}}},
                     {"camera", QJsonObject{{"target", toJson(s.camera.target)},
                                            {"distance", s.camera.distance},
                                            {"yaw_deg", s.camera.yawDeg},
                                            {"pitch_deg", s.camera.pitchDeg}}}};
    if (s.hand)
        root["hand"] =
            QJsonObject{{"file", QString::fromStdString(s.hand->filePath)},
                        {"pose", poseJson(s.hand->worldFromHand, s.hand->rotationAsWritten)}};
    return QJsonDocument(root).toJson(QJsonDocument::Indented).toStdString();
}

void saveScene(const Scene& scene, const std::string& path) {
    QSaveFile f(QString::fromStdString(path));
    if (!f.open(QIODevice::WriteOnly))
        throw SceneError(Text(TG_TEXT("trigrasp::scene", "cannot write scene '%1': %2"),
                              {path, f.errorString().toStdString()}));
    const std::string text = serializeScene(scene);
    f.write(text.data(), static_cast<qint64>(text.size()));
    if (!f.commit())
        throw SceneError(Text(TG_TEXT("trigrasp::scene", "cannot write scene '%1': %2"),
                              {path, f.errorString().toStdString()}));
}

namespace {

std::string besideScene(const std::string& path, const std::string& scenePath) {
    const QString p = QString::fromStdString(path);
    if (QFileInfo(p).isAbsolute()) return path;
    return QFileInfo(QString::fromStdString(scenePath)).dir().filePath(p).toStdString();
}

}  // namespace

std::string resolveMeshPath(const Scene& scene, const std::string& scenePath) {
    return besideScene(scene.object.meshPath, scenePath);
}

std::string resolveHandPath(const Scene& scene, const std::string& scenePath) {
    return scene.hand ? besideScene(scene.hand->filePath, scenePath) : std::string();
}

MeshLoadResult loadSceneMesh(const Scene& scene, const std::string& scenePath) {
    try {
        return loadMesh(resolveMeshPath(scene, scenePath), scene.object.unitScale);
    } catch (const MeshLoadCancelled&) {
        throw;
    } catch (const MeshLoadError& e) {
        throw MeshLoadError(
            Text(TG_TEXT("trigrasp::scene", "%1: %2"), {std::string("object.mesh"), e.text()}));
    }
}

}  // namespace trigrasp::scene
