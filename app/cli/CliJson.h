// What the JSON-printing subcommands share: vectors as arrays, the indented
// document on standard output, and one line on standard error for a failure.
#pragma once

#include "Command.h"

#include <Eigen/Core>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <cstdio>
#include <exception>

namespace trigrasp::cli {

inline QJsonArray jsonVector(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

/// The object, indented, on standard output; returns kOk.
inline int printJson(const QJsonObject& o) {
    std::fputs(QJsonDocument(o).toJson(QJsonDocument::Indented).constData(), stdout);
    return kOk;
}

/// "trigrasp-cli COMMAND: what went wrong" on standard error; returns status.
inline int reportError(const char* command, const std::exception& e, int status = kBadInput) {
    std::fprintf(stderr, "trigrasp-cli %s: %s\n", command, e.what());
    return status;
}

}  // namespace trigrasp::cli
