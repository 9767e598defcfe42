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

namespace trigrasp::scene {
namespace {

constexpr const char* kFormat = "trigrasp.scene/1";

std::string quoted(const std::string& text) {
    std::string q;
    q.reserve(text.size() + 2);
    q += '"';
    q += text;
    q += '"';
    return q;
}

[[noreturn]] void fail(const std::string& where, const std::string& what) {
    throw SceneError(where + ": " + what);
}

using grasp::formatNumber;
using grasp::formatVector;

std::string count(qsizetype n, const char* one, const char* many) {
    return std::to_string(n) + " " + (n == 1 ? one : many);
}

/// What came, as an error message shows it: the value itself for a number,
/// a boolean or a string, and the count for an array ("2 numbers").
std::string describe(const QJsonValue& v) {
    switch (v.type()) {
        case QJsonValue::Null: return "null";
        case QJsonValue::Bool: return v.toBool() ? "true" : "false";
        case QJsonValue::Double: return formatNumber(v.toDouble());
        case QJsonValue::String: return quoted(v.toString().toStdString());
        case QJsonValue::Array: {
            const QJsonArray a = v.toArray();
            const bool numbers = std::all_of(a.begin(), a.end(), [](const QJsonValue& e) { return e.isDouble(); });
            if (a.isEmpty()) return "an empty array";
            return numbers ? count(a.size(), "number", "numbers") : "an array of " + count(a.size(), "entry", "entries");
        }
        case QJsonValue::Object: return "an object";
        default: return "nothing";
    }
}

double number(const QJsonValue& v, const std::string& field) {
    if (!v.isDouble()) fail(field, "expected a number, got " + describe(v));
    const double d = v.toDouble();
    if (!std::isfinite(d)) fail(field, "expected a finite number, got " + formatNumber(d));
    return d;
}

Eigen::Vector3d vec3(const QJsonValue& v, const std::string& field) {
    if (!v.isArray() || v.toArray().size() != 3)
        fail(field, "expected an array of 3 numbers, got " + describe(v));
    const QJsonArray a = v.toArray();
    return {number(a[0], field + "[0]"), number(a[1], field + "[1]"), number(a[2], field + "[2]")};
}

QJsonObject object(const QJsonValue& v, const std::string& field) {
    if (!v.isObject()) fail(field, "expected an object, got " + describe(v));
    return v.toObject();
}

QJsonArray array(const QJsonValue& v, const std::string& field, qsizetype size) {
    if (!v.isArray()) fail(field, "expected an array, got " + describe(v));
    const QJsonArray a = v.toArray();
    if (size >= 0 && a.size() != size)
        fail(field, "expected " + std::to_string(size) + " entries, got " + std::to_string(a.size()));
    return a;
}

double positive(const QJsonValue& v, const std::string& field) {
    const double d = number(v, field);
    if (!(d > 0)) fail(field, "expected a positive number, got " + formatNumber(d));
    return d;
}

bool boolean(const QJsonValue& v, const std::string& field) {
    if (!v.isBool()) fail(field, "expected true or false, got " + describe(v));
    return v.toBool();
}

QJsonArray toJson(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

/// The rotation [x, y, z, angle_rad] as written gives exactly this matrix.
Eigen::Matrix3d rotationOf(const Eigen::Vector4d& axisAngle) {
    return Eigen::AngleAxisd(axisAngle[3], axisAngle.head<3>().normalized()).toRotationMatrix();
}

/// Reads a pose; WRITTEN receives the rotation's four numbers as they came.
Eigen::Isometry3d pose(const QJsonValue& v, const std::string& field, std::optional<Eigen::Vector4d>& written) {
    Eigen::Isometry3d p = Eigen::Isometry3d::Identity();
    written.reset();
    if (v.isUndefined()) return p;
    const QJsonObject o = object(v, field);
    if (o.contains("position")) p.translation() = vec3(o["position"], field + ".position");
    if (o.contains("rotation_axis_angle")) {
        const std::string f = field + ".rotation_axis_angle";
        if (!o["rotation_axis_angle"].isArray() || o["rotation_axis_angle"].toArray().size() != 4)
            fail(f, "expected [x, y, z, angle_rad], got " + describe(o["rotation_axis_angle"]));
        const QJsonArray a = o["rotation_axis_angle"].toArray();
        const Eigen::Vector3d axis(number(a[0], f + "[0]"), number(a[1], f + "[1]"), number(a[2], f + "[2]"));
        if (axis.norm() == 0.0) fail(f, "expected a non-zero axis, got " + formatVector(axis));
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

Scene parseScene(const std::string& jsonText, const std::string& sourceName) {
    const QByteArray bytes = QByteArray::fromStdString(jsonText);
    if (bytes.trimmed().isEmpty())
        fail(sourceName, "expected a scene document (a JSON object), got " +
                             std::string(bytes.isEmpty() ? "an empty file" : "only white space"));
    QJsonParseError err{};
    const QJsonDocument doc = QJsonDocument::fromJson(bytes, &err);
    if (err.error != QJsonParseError::NoError) {
        const QByteArray before = bytes.left(err.offset);
        const auto line = before.count('\n') + 1, column = err.offset - (before.lastIndexOf('\n') + 1) + 1;
        fail(sourceName, "expected valid JSON, got " + err.errorString().toStdString() + " at line " +
                             std::to_string(line) + ", column " + std::to_string(column));
    }
    if (!doc.isObject()) fail(sourceName, "expected a JSON object at the top level, got an array");
    const QJsonObject root = doc.object();
    const QString format = root["format"].toString();
    if (format != kFormat) {
        bool numeric = false;
        const int version = format.startsWith("trigrasp.scene/") ? format.mid(15).toInt(&numeric) : 0;
        if (numeric && version > 1)
            fail("format", "the file is " + quoted(format.toStdString()) + ", written by a newer TriGrasp; this one reads " +
                               quoted(kFormat) + " only");
        fail("format", "expected " + quoted(kFormat) + ", got " +
                           (root["format"].isString() ? quoted(format.toStdString()) : describe(root["format"])));
    }
    Scene s;
    const QJsonObject obj = object(root["object"], "object");
    if (!obj["mesh"].isString()) fail("object.mesh", "expected a file path, got " + describe(obj["mesh"]));
    s.object.meshPath = obj["mesh"].toString().toStdString();
    if (obj.contains("unit_scale")) s.object.unitScale = number(obj["unit_scale"], "object.unit_scale");
    if (!(s.object.unitScale > 0)) fail("object.unit_scale", "expected a positive scale, got " + formatNumber(s.object.unitScale));
    s.object.worldFromObject = pose(obj["pose"], "object.pose", s.object.rotationAsWritten);
    if (obj.contains("mass_kg")) s.object.massKg = positive(obj["mass_kg"], "object.mass_kg");
    if (obj.contains("density_kg_m3"))
        s.object.densityKgPerM3 = positive(obj["density_kg_m3"], "object.density_kg_m3");
    if (obj.contains("center_of_mass"))
        s.object.centerOfMassOverride = vec3(obj["center_of_mass"], "object.center_of_mass");

    const QJsonValue cv = root["contacts"];
    if (!cv.isArray() || cv.toArray().size() != 3)
        fail("contacts", "expected an array of 3 contacts, got " +
                             (cv.isArray() ? std::to_string(cv.toArray().size()) + " entries" : describe(cv)));
    for (int i = 0; i < 3; ++i) {
        const std::string f = "contacts[" + std::to_string(i) + "]";
        const QJsonObject c = object(cv.toArray()[i], f);
        s.contacts[i].position = vec3(c["position"], f + ".position");
        s.contacts[i].normalInward = vec3(c["normal"], f + ".normal");
        if (s.contacts[i].normalInward.norm() == 0.0)
            fail(f + ".normal", "expected a non-zero normal, got " + formatVector(s.contacts[i].normalInward));
        // Unit to rounding already: keep the written digits, so a save/load round trip is exact.
        if (std::abs(s.contacts[i].normalInward.norm() - 1.0) > 1e-12) s.contacts[i].normalInward.normalize();
    }
    const QJsonObject fr = object(root["friction"], "friction");
    s.friction.mu0 = number(fr["mu0"], "friction.mu0");
    s.friction.safetyFactor = number(fr["safety_factor"], "friction.safety_factor");
    if (!(s.friction.mu0 > 0)) fail("friction.mu0", "expected a positive number, got " + formatNumber(s.friction.mu0));
    if (!(s.friction.safetyFactor > 0 && s.friction.safetyFactor < 1))
        fail("friction.safety_factor",
             "expected a number strictly between 0 and 1, got " + formatNumber(s.friction.safetyFactor));

    if (root.contains("fingers")) {
        const QJsonArray fa = array(root["fingers"], "fingers", 3);
        for (int i = 0; i < 3; ++i) {
            const std::string f = "fingers[" + std::to_string(i) + "]";
            const QJsonObject o = object(fa[i], f);
            if (o.contains("capsule_radius")) s.fingers[i].capsuleRadius = positive(o["capsule_radius"], f + ".capsule_radius");
            if (o.contains("capsule_length")) s.fingers[i].capsuleLength = positive(o["capsule_length"], f + ".capsule_length");
            if (o.contains("max_force")) s.fingers[i].maxForceNewton = positive(o["max_force"], f + ".max_force");
            if (s.fingers[i].capsuleLength < 2 * s.fingers[i].capsuleRadius)
                fail(f + ".capsule_length", "expected at least twice capsule_radius, " +
                                                formatNumber(2 * s.fingers[i].capsuleRadius) + ", got " +
                                                formatNumber(s.fingers[i].capsuleLength) + " (radius " +
                                                formatNumber(s.fingers[i].capsuleRadius) + ")");
        }
    }
    if (root.contains("external_wrench")) {
        const QJsonArray w = array(root["external_wrench"], "external_wrench", 6);  // [Fx, Fy, Fz, Mx, My, Mz]
        for (int i = 0; i < 6; ++i) s.externalWrench[i] = number(w[i], "external_wrench[" + std::to_string(i) + "]");
    }
    if (root.contains("environment")) {
        const QJsonObject e = object(root["environment"], "environment");
        if (e.contains("table")) s.environment.hasTable = boolean(e["table"], "environment.table");
        if (e.contains("table_height")) s.environment.tableHeight = number(e["table_height"], "environment.table_height");
        if (e.contains("gravity")) s.environment.gravity = vec3(e["gravity"], "environment.gravity");
        const QJsonArray boxes = e.contains("boxes") ? array(e["boxes"], "environment.boxes", -1) : QJsonArray();
        for (int i = 0; i < boxes.size(); ++i) {
            const std::string f = "environment.boxes[" + std::to_string(i) + "]";
            const QJsonObject b = object(boxes[i], f);
            BoxDesc box;
            box.worldFromBox = pose(b["pose"], f + ".pose", box.rotationAsWritten);
            box.halfExtents = vec3(b["half_extents"], f + ".half_extents");
            if (!(box.halfExtents.minCoeff() > 0))
                fail(f + ".half_extents", "expected three positive numbers, got " + formatVector(box.halfExtents));
            s.environment.boxes.push_back(box);
        }
    }
    if (root.contains("camera")) {
        const QJsonObject c = object(root["camera"], "camera");
        s.camera.given = true;
        if (c.contains("target")) s.camera.target = vec3(c["target"], "camera.target");
        if (c.contains("distance")) s.camera.distance = positive(c["distance"], "camera.distance");
        if (c.contains("yaw_deg")) s.camera.yawDeg = number(c["yaw_deg"], "camera.yaw_deg");
        if (c.contains("pitch_deg")) s.camera.pitchDeg = number(c["pitch_deg"], "camera.pitch_deg");
    }
    return s;
}

Scene loadScene(const std::string& path) {
    QFile f(QString::fromStdString(path));
    if (!f.open(QIODevice::ReadOnly))
        throw SceneError("cannot open scene '" + path + "': " + f.errorString().toStdString());
    return parseScene(f.readAll().toStdString(), path);
}

std::string serializeScene(const Scene& s) {
    QJsonObject obj{{"mesh", QString::fromStdString(s.object.meshPath)},
                    {"unit_scale", s.object.unitScale},
                    {"pose", poseJson(s.object.worldFromObject, s.object.rotationAsWritten)}};
    if (s.object.massKg) obj["mass_kg"] = *s.object.massKg;
    if (s.object.densityKgPerM3) obj["density_kg_m3"] = *s.object.densityKgPerM3;
    if (s.object.centerOfMassOverride) obj["center_of_mass"] = toJson(*s.object.centerOfMassOverride);
    QJsonArray contacts, fingers, boxes, wrench;
    for (const auto& c : s.contacts)
        contacts.append(QJsonObject{{"position", toJson(c.position)}, {"normal", toJson(c.normalInward)}});
    for (const auto& f : s.fingers) {
        QJsonObject o{{"capsule_radius", f.capsuleRadius}, {"capsule_length", f.capsuleLength}};
        if (f.maxForceNewton) o["max_force"] = *f.maxForceNewton;
        fingers.append(o);
    }
    for (const auto& b : s.environment.boxes)
        boxes.append(QJsonObject{{"pose", poseJson(b.worldFromBox, b.rotationAsWritten)}, {"half_extents", toJson(b.halfExtents)}});
    for (int i = 0; i < 6; ++i) wrench.append(s.externalWrench[i]);
    const QJsonObject root{
        {"format", kFormat},
        {"object", obj},
        {"contacts", contacts},
        {"friction", QJsonObject{{"mu0", s.friction.mu0}, {"safety_factor", s.friction.safetyFactor}}},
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
    return QJsonDocument(root).toJson(QJsonDocument::Indented).toStdString();
}

void saveScene(const Scene& scene, const std::string& path) {
    QSaveFile f(QString::fromStdString(path));
    if (!f.open(QIODevice::WriteOnly))
        throw SceneError("cannot write scene '" + path + "': " + f.errorString().toStdString());
    const std::string text = serializeScene(scene);
    f.write(text.data(), static_cast<qint64>(text.size()));
    if (!f.commit())
        throw SceneError("cannot write scene '" + path + "': " + f.errorString().toStdString());
}

std::string resolveMeshPath(const Scene& scene, const std::string& scenePath) {
    const QString mesh = QString::fromStdString(scene.object.meshPath);
    if (QFileInfo(mesh).isAbsolute()) return scene.object.meshPath;
    return QFileInfo(QString::fromStdString(scenePath)).dir().filePath(mesh).toStdString();
}

MeshLoadResult loadSceneMesh(const Scene& scene, const std::string& scenePath) {
    try {
        return loadMesh(resolveMeshPath(scene, scenePath), scene.object.unitScale);
    } catch (const MeshLoadCancelled&) {
        throw;
    } catch (const MeshLoadError& e) {
        throw MeshLoadError(std::string("object.mesh: ") + e.what());
    }
}

}  // namespace trigrasp::scene
