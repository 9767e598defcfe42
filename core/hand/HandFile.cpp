// The *.hand.json reader (QtCore's JSON): every field checked, errors naming
// the file and the field, then the URDF through HandModel.
#include "hand/HandFile.h"

#include <QByteArray>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <cmath>
#include <filesystem>
#include <set>

#include "grasp/GraspTypes.h"
#include "hand/UrdfText.h"
#include "json/JsonDocument.h"

namespace trigrasp::hand {

namespace {

using grasp::formatNumber;

class Reader {
public:
    explicit Reader(std::string source) : source_(std::move(source)) {}

    [[noreturn]] void fail(const std::string& field, Text what) const {
        throw HandError(
            Text(TG_TEXT("trigrasp::hand", "%1: %2: %3"), {source_, field, std::move(what)}));
    }

    static Text describe(const QJsonValue& v) {
        switch (v.type()) {
            case QJsonValue::Null:
                return Text(TG_TEXT("trigrasp::hand", "null"));
            case QJsonValue::Bool:
                return Text(v.toBool() ? "true" : "false");
            case QJsonValue::Double:
                return Text(formatNumber(v.toDouble()));
            case QJsonValue::String: {
                std::string quoted(1, '"');
                quoted.append(json::printable(v.toString())).push_back('"');
                return Text(quoted);
            }
            case QJsonValue::Array:
                return Text(TG_TEXT("trigrasp::hand", "an array"));
            case QJsonValue::Object:
                return Text(TG_TEXT("trigrasp::hand", "an object"));
            default:
                break;
        }
        return Text(TG_TEXT("trigrasp::hand", "nothing"));
    }

    std::string string(const QJsonObject& o, const char* key, const std::string& field) const {
        const QJsonValue v = o.value(key);
        if (!v.isString() || v.toString().isEmpty())
            fail(field, Text(TG_TEXT("trigrasp::hand", "expected a non-empty string, got %1"),
                             {describe(v)}));
        return v.toString().toStdString();
    }

    double positive(const QJsonValue& v, const std::string& field, bool zeroAllowed) const {
        const double d = v.toDouble();
        if (!v.isDouble() || !std::isfinite(d) || d < 0 || (!zeroAllowed && d == 0))
            fail(field,
                 zeroAllowed
                     ? Text(TG_TEXT("trigrasp::hand", "expected a number of at least 0, got %1"),
                            {describe(v)})
                     : Text(TG_TEXT("trigrasp::hand", "expected a positive number, got %1"),
                            {describe(v)}));
        return d;
    }

    std::optional<double> optionalPositive(const QJsonObject& o, const char* key,
                                           const std::string& field) const {
        if (!o.contains(key)) return std::nullopt;
        return positive(o.value(key), field + "." + key, false);
    }

    int integer(const QJsonValue& v, const std::string& field, double lo, double hi) const {
        const double d = v.toDouble();
        if (!v.isDouble() || d != std::floor(d) || d < lo || d > hi)
            fail(field,
                 Text(TG_TEXT("trigrasp::hand", "expected a whole number from %1 to %2, got %3"),
                      {formatNumber(lo), formatNumber(hi), describe(v)}));
        return int(d);
    }

    QJsonObject object(const QJsonValue& v, const std::string& field) const {
        if (!v.isObject())
            fail(field,
                 Text(TG_TEXT("trigrasp::hand", "expected an object, got %1"), {describe(v)}));
        return v.toObject();
    }

    FingerSpec finger(const QJsonValue& v, const std::string& field) const {
        const QJsonObject o = object(v, field);
        FingerSpec f;
        f.tipLink = string(o, "tip_link", field + ".tip_link");
        f.radius = positive(o.value("radius"), field + ".radius", true);
        return f;
    }

    ServoSpec servo(const QJsonValue& v, const std::string& field) const {
        const QJsonObject o = object(v, field);
        ServoSpec s;
        s.id = integer(o.value("id"), field + ".id", 0, 252);
        s.model = string(o, "model", field + ".model");
        s.zeroOffsetTicks =
            integer(o.value("zero_offset_ticks"), field + ".zero_offset_ticks", -1048575, 1048575);
        const QJsonValue dir = o.value("direction");
        if (!dir.isDouble() || (dir.toDouble() != 1 && dir.toDouble() != -1))
            fail(field + ".direction",
                 Text(TG_TEXT("trigrasp::hand", "expected 1 or -1, got %1"), {describe(dir)}));
        s.direction = int(dir.toDouble());
        s.torqueConstantNmPerA = optionalPositive(o, "torque_constant_nm_per_a", field);
        s.currentUnitMa = optionalPositive(o, "current_unit_ma", field);
        s.stiffnessNmPerRad = optionalPositive(o, "stiffness_nm_per_rad", field);
        return s;
    }

private:
    std::string source_;
};

}  // namespace

HandFile parseHandFile(const std::string& jsonText, const std::string& sourceName,
                       const std::string& baseDir) {
    const Reader r(sourceName);
    QJsonParseError error{};
    const QJsonDocument doc =
        QJsonDocument::fromJson(QByteArray(jsonText.data(), qsizetype(jsonText.size())), &error);
    if (error.error != QJsonParseError::NoError)
        throw HandError(
            Text(TG_TEXT("trigrasp::hand", "%1: not valid JSON at character %2: %3"),
                 {sourceName, std::to_string(error.offset), error.errorString().toStdString()}));
    const QJsonObject root =
        r.object(doc.isObject() ? QJsonValue(doc.object()) : QJsonValue(), "(top level)");
    const QJsonValue format = root.value("format");
    if (format.toString() != "trigrasp.hand/1")
        r.fail("format", Text(TG_TEXT("trigrasp::hand", "expected \"trigrasp.hand/1\", got %1"),
                              {Reader::describe(format)}));
    HandFile f;
    f.urdf = r.string(root, "urdf", "urdf");
    std::filesystem::path urdf(f.urdf);
    f.urdfPath = (urdf.is_relative() ? std::filesystem::path(baseDir) / urdf : urdf)
                     .lexically_normal()
                     .string();
    const QJsonValue fingers = root.value("fingers");
    if (!fingers.isArray() || fingers.toArray().size() != 3)
        r.fail("fingers",
               Text(TG_TEXT("trigrasp::hand", "expected an array of 3 fingers, got %1"),
                    {fingers.isArray() ? Text(std::to_string(fingers.toArray().size()) + " entries")
                                       : Reader::describe(fingers)}));
    for (int i = 0; i < 3; ++i)
        f.fingers[i] = r.finger(fingers.toArray().at(i), "fingers[" + std::to_string(i) + "]");
    if (root.contains("torque_limits")) {
        const QJsonObject limits = r.object(root.value("torque_limits"), "torque_limits");
        for (auto it = limits.begin(); it != limits.end(); ++it)
            f.torqueLimits[it.key().toStdString()] =
                r.positive(it.value(), "torque_limits." + json::printable(it.key()), false);
    }
    if (root.contains("servos")) {
        const QJsonObject servos = r.object(root.value("servos"), "servos");
        std::set<int> ids;
        for (auto it = servos.begin(); it != servos.end(); ++it) {
            // A key is shown escaped, so that a message stays one line.
            const std::string field = "servos." + json::printable(it.key());
            const ServoSpec s = r.servo(it.value(), field);
            if (!ids.insert(s.id).second)
                r.fail(field + ".id",
                       Text(TG_TEXT("trigrasp::hand", "the ID %1 is another joint's too"),
                            {std::to_string(s.id)}));
            f.servos[it.key().toStdString()] = s;
        }
    }
    return f;
}

HandFile readHandFile(const std::string& path) {
    const std::string dir = std::filesystem::path(path).parent_path().string();
    HandFile f = parseHandFile(readTextFile(path), path, dir.empty() ? "." : dir);
    f.path = path;
    return f;
}

LoadedHand loadHand(const std::string& path) {
    HandFile file = readHandFile(path);
    HandModel model = HandModel::fromUrdfFile(file.urdfPath, file.fingers, file.torqueLimits);
    for (const auto& [joint, servo] : file.servos) {
        const int i = model.jointIndex(joint);
        if (i < 0 || !model.joints()[i].moving())
            throw HandError(
                Text(TG_TEXT("trigrasp::hand", "%1: servos.%2: not a moving joint of %3"),
                     {path, json::printable(QString::fromStdString(joint)), file.urdfPath}));
    }
    return {std::move(file), std::move(model)};
}

LoadedHand loadBareUrdf(const std::string& urdfPath, const std::array<std::string, 3>& tipLinks) {
    HandFile file;
    file.urdf = urdfPath;
    file.urdfPath = urdfPath;
    for (int i = 0; i < 3; ++i) file.fingers[i] = FingerSpec{tipLinks[i], 0.0};
    HandModel model = HandModel::fromUrdfFile(urdfPath, file.fingers);
    return {std::move(file), std::move(model)};
}

}  // namespace trigrasp::hand
