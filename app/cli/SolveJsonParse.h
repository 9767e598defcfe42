// Reading trigrasp.problem/1: every field checked at the door.
#pragma once

#include "SolveJson.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonParseError>
#include <cmath>

namespace trigrasp::cli {
namespace detail_parse {

using grasp::InputError;

[[noreturn]] inline void fail(const QString& field, const QString& what) {
    throw InputError((field + ": " + what).toStdString());
}

inline QString kind(const QJsonValue& v) {
    switch (v.type()) {
    case QJsonValue::Null: return "null";
    case QJsonValue::Bool: return "a boolean";
    case QJsonValue::Double: return "a number";
    case QJsonValue::String: return "a string";
    case QJsonValue::Array: return "an array";
    case QJsonValue::Object: return "an object";
    default: return "nothing";
    }
}

// QJsonDocument rejects NaN/Infinity literals and overflowing numbers such
// as 1e999 only with a generic "illegal value"/"illegal number"; a scan of
// the text outside strings names the problem first.
inline void rejectNonFiniteLiterals(const QByteArray& text) {
    bool inString = false;
    for (qsizetype i = 0; i < text.size(); ++i) {
        const char c = text[i];
        if (inString) {
            if (c == '\\') ++i;
            else if (c == '"') inString = false;
            continue;
        }
        if (c == '"') { inString = true; continue; }
        const QByteArray rest = text.mid(i, 8).toLower();
        if (rest.startsWith("nan") || rest.startsWith("inf") || rest.startsWith("-inf"))
            fail("document", "expected finite JSON numbers, got a NaN/Infinity literal at byte " + QString::number(i));
        if ((c >= '0' && c <= '9') || c == '-') {
            qsizetype j = i;
            while (j < text.size() && QByteArrayView("0123456789+-.eE").contains(text[j])) ++j;
            const QByteArray token = text.mid(i, j - i);
            bool ok = false;
            const double v = token.toDouble(&ok);
            if (!ok && token.size() > 1 && !std::isfinite(v))
                fail("document", "expected finite JSON numbers, got the overflowing number " + QString(token) +
                                     " at byte " + QString::number(i));
            i = j - 1;
        }
    }
}

inline double number(const QJsonValue& v, const QString& field) {
    if (v.isUndefined()) fail(field, "missing; expected a number");
    if (!v.isDouble()) fail(field, "expected a number, got " + kind(v));
    const double d = v.toDouble();
    if (!std::isfinite(d)) fail(field, "expected a finite number, got an overflowing or non-finite value");
    return d;
}

inline QJsonArray array(const QJsonValue& v, const QString& field, qsizetype size, const QString& what) {
    if (v.isUndefined()) fail(field, "missing; expected " + what);
    if (!v.isArray()) fail(field, "expected " + what + ", got " + kind(v));
    const QJsonArray a = v.toArray();
    if (size >= 0 && a.size() != size)
        fail(field, "expected " + what + ", got " + QString::number(a.size()) + " elements");
    return a;
}

inline grasp::Vec3 vec3(const QJsonValue& v, const QString& field) {
    const QJsonArray a = array(v, field, 3, "an array of 3 numbers");
    return {number(a[0], field + "[0]"), number(a[1], field + "[1]"), number(a[2], field + "[2]")};
}

inline grasp::Triple triple(const QJsonValue& v, const QString& field, const QString& what) {
    const QJsonArray a = array(v, field, 3, what);
    grasp::Triple t;
    for (int j = 0; j < 3; ++j) t[j] = vec3(a[j], field + "[" + QString::number(j) + "]");
    return t;
}

inline QJsonObject object(const QJsonValue& v, const QString& field) {
    if (v.isUndefined()) fail(field, "missing; expected an object");
    if (!v.isObject()) fail(field, "expected an object, got " + kind(v));
    return v.toObject();
}

inline ProblemStep step(const QJsonValue& v, const QString& field) {
    const QJsonObject o = object(v, field);
    ProblemStep s;
    s.fingertips = triple(o["fingertips"], field + ".fingertips", "3 fingertip positions [x,y,z]");
    const QJsonArray w = array(o["wrench"], field + ".wrench", 6, "an array of 6 numbers [Fx,Fy,Fz,Mx,My,Mz]");
    for (int i = 0; i < 6; ++i) s.wrench[i] = number(w[i], field + ".wrench[" + QString::number(i) + "]");
    return s;
}

}  // namespace detail_parse

inline Problem parseProblem(const QByteArray& text) {
    using namespace detail_parse;
    rejectNonFiniteLiterals(text);
    QJsonParseError err;
    const QJsonDocument doc = QJsonDocument::fromJson(text, &err);
    if (err.error != QJsonParseError::NoError)
        fail("document", "expected valid JSON, got " + err.errorString() + " at byte " + QString::number(err.offset));
    if (!doc.isObject()) fail("document", "expected a JSON object");
    const QJsonObject root = doc.object();
    if (root["format"].toString() != "trigrasp.problem/1")
        fail("format", "expected \"trigrasp.problem/1\", got " +
                           (root["format"].isString() ? "\"" + root["format"].toString() + "\"" : kind(root["format"])));
    Problem p;
    const QJsonObject friction = object(root["friction"], "friction");
    p.spec.friction.mu0 = number(friction["mu0"], "friction.mu0");
    p.spec.friction.safetyFactor = number(friction["safety_factor"], "friction.safety_factor");
    if (root.contains("max_force")) {
        const QJsonArray a = array(root["max_force"], "max_force", 3, "an array of 3 forces in newtons");
        p.spec.maxForceNewton = std::array<double, 3>{number(a[0], "max_force[0]"), number(a[1], "max_force[1]"),
                                                      number(a[2], "max_force[2]")};
    }
    const QJsonArray contacts = array(root["contacts"], "contacts", 3, "3 contacts");
    for (int j = 0; j < 3; ++j) {
        const QString f = "contacts[" + QString::number(j) + "]";
        const QJsonObject c = object(contacts[j], f);
        p.spec.contacts[j].position = vec3(c["position"], f + ".position");
        p.spec.contacts[j].normalInward = vec3(c["normal"], f + ".normal");
    }
    if (root.contains("initial_grasp_force"))
        p.spec.initialGraspForce = triple(root["initial_grasp_force"], "initial_grasp_force", "3 forces [fx,fy,fz]");
    const QJsonArray steps = array(root["steps"], "steps", -1, "an array of steps");
    for (qsizetype i = 0; i < steps.size(); ++i) p.steps.push_back(step(steps[i], "steps[" + QString::number(i) + "]"));
    return p;
}

}  // namespace trigrasp::cli
