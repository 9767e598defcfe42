// What the JSON-printing subcommands share: vectors as arrays, the indented
// document on standard output, and one line on standard error for a failure.
#pragma once

#include <Eigen/Core>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <cstdio>
#include <exception>

#include "Command.h"

namespace trigrasp::cli {

inline QJsonArray jsonVector(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

/// Flushes standard output: kOk, or kFailure with a line on standard error
/// when it could not be written (a full disk, a closed pipe).
inline int finishStdout(const char* command) {
    if (std::fflush(stdout) == 0 && !std::ferror(stdout)) return kOk;
    std::fprintf(stderr, "trigrasp-cli %s: could not write standard output\n", command);
    return kFailure;
}

/// The object, indented, on standard output; kOk, or kFailure when standard
/// output could not be written.
inline int printJson(const QJsonObject& o, const char* command) {
    std::fputs(QJsonDocument(o).toJson(QJsonDocument::Indented).constData(), stdout);
    return finishStdout(command);
}

/// "trigrasp-cli COMMAND: what went wrong" on standard error; returns status.
inline int reportError(const char* command, const std::exception& e, int status = kBadInput) {
    std::fprintf(stderr, "trigrasp-cli %s: %s\n", command, e.what());
    return status;
}

}  // namespace trigrasp::cli
