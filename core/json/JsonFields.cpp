#include "json/JsonFields.h"

#include <algorithm>
#include <cmath>

#include "grasp/GraspTypes.h"
#include "json/JsonDocument.h"

namespace trigrasp::json {

using grasp::formatNumber;

void fail(const std::string& field, Text what) { throw JsonError(field, std::move(what)); }

Text entries(long long n) {
    return n == 1 ? Text(TG_TEXT("trigrasp::json", "1 entry"))
                  : Text(TG_TEXT("trigrasp::json", "%1 entries"), {std::to_string(n)});
}

Text describe(const QJsonValue& v) {
    switch (v.type()) {
        case QJsonValue::Null:
            return std::string("null");
        case QJsonValue::Bool:
            return std::string(v.toBool() ? "true" : "false");
        case QJsonValue::Double:
            return formatNumber(v.toDouble());
        case QJsonValue::String: {
            // Appended piecewise: GCC 12 warns (-Wrestrict, a false positive) on
            // "\"" + std::string at -O3.
            std::string quoted(1, '"');
            quoted.append(printable(v.toString()));
            quoted.push_back('"');
            return quoted;
        }
        case QJsonValue::Array: {
            const QJsonArray a = v.toArray();
            const bool numbers =
                std::all_of(a.begin(), a.end(), [](const QJsonValue& e) { return e.isDouble(); });
            if (a.isEmpty()) return Text(TG_TEXT("trigrasp::json", "an empty array"));
            if (!numbers)
                return Text(TG_TEXT("trigrasp::json", "an array of %1"), {entries(a.size())});
            return a.size() == 1
                       ? Text(TG_TEXT("trigrasp::json", "1 number"))
                       : Text(TG_TEXT("trigrasp::json", "%1 numbers"), {std::to_string(a.size())});
        }
        case QJsonValue::Object:
            return Text(TG_TEXT("trigrasp::json", "an object"));
        default:
            return Text(TG_TEXT("trigrasp::json", "nothing"));
    }
}

double number(const QJsonValue& v, const std::string& field) {
    if (!v.isDouble())
        fail(field, Text(TG_TEXT("trigrasp::json", "expected a number, got %1"), {describe(v)}));
    const double d = v.toDouble();
    if (!std::isfinite(d))
        fail(field, Text(TG_TEXT("trigrasp::json", "expected a finite number, got %1"),
                         {formatNumber(d)}));
    return d;
}

double positive(const QJsonValue& v, const std::string& field) {
    const double d = number(v, field);
    if (!(d > 0))
        fail(field, Text(TG_TEXT("trigrasp::json", "expected a positive number, got %1"),
                         {formatNumber(d)}));
    return d;
}

bool boolean(const QJsonValue& v, const std::string& field) {
    if (!v.isBool())
        fail(field,
             Text(TG_TEXT("trigrasp::json", "expected true or false, got %1"), {describe(v)}));
    return v.toBool();
}

Eigen::Vector3d vec3(const QJsonValue& v, const std::string& field) {
    if (!v.isArray() || v.toArray().size() != 3)
        fail(field, Text(TG_TEXT("trigrasp::json", "expected an array of 3 numbers, got %1"),
                         {describe(v)}));
    const QJsonArray a = v.toArray();
    return {number(a[0], element(field, 0)), number(a[1], element(field, 1)),
            number(a[2], element(field, 2))};
}

QJsonObject object(const QJsonValue& v, const std::string& field) {
    if (!v.isObject())
        fail(field, Text(TG_TEXT("trigrasp::json", "expected an object, got %1"), {describe(v)}));
    return v.toObject();
}

QJsonArray array(const QJsonValue& v, const std::string& field, long long size) {
    if (!v.isArray())
        fail(field, Text(TG_TEXT("trigrasp::json", "expected an array, got %1"), {describe(v)}));
    const QJsonArray a = v.toArray();
    if (size >= 0 && a.size() != size)
        fail(field, Text(TG_TEXT("trigrasp::json", "expected %1 entries, got %2"),
                         {std::to_string(size), std::to_string(a.size())}));
    return a;
}

QJsonArray arrayOf(const QJsonValue& v, const std::string& field, long long size,
                   const Text& what) {
    if (!v.isArray() || v.toArray().size() != size)
        //: %1 names what the field holds ("an array of 3 contacts").
        fail(field, Text(TG_TEXT("trigrasp::json", "expected %1, got %2"),
                         {what, v.isArray() ? entries(v.toArray().size()) : describe(v)}));
    return v.toArray();
}

void onlyKeys(const QJsonObject& o, const std::string& path,
              std::initializer_list<const char*> allowed) {
    for (auto it = o.begin(); it != o.end(); ++it) {
        const QString key = it.key();
        if (std::any_of(allowed.begin(), allowed.end(),
                        [&](const char* k) { return key == QLatin1String(k); }))
            continue;
        std::string list;
        for (const char* k : allowed) list += (list.empty() ? "" : ", ") + std::string(k);
        //: %1 lists the keys the object may have.
        fail(member(path, printable(key)),
             Text(TG_TEXT("trigrasp::json", "expected one of the keys %1, got an unknown key"),
                  {list}));
    }
}

}  // namespace trigrasp::json
