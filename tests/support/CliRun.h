// Runs build/bin/trigrasp-cli with ARGS and keeps what it said: its exit
// status, its standard output (as bytes, or read as one JSON object), its
// standard error. A run that outlasts its time is killed.
#pragma once

#include <QByteArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QString>
#include <QStringList>

namespace trigrasp::test {

/// What the CLI wrote, byte for byte.
struct CliOutput {
    int code = -1;
    QByteArray out, err;
    QJsonObject json() const { return QJsonDocument::fromJson(out).object(); }
};

inline CliOutput runCliBytes(const QStringList& args, int timeoutMs = 60000) {
    QProcess p;
    p.start(QString(TRIGRASP_BINARY_DIR) + "/bin/trigrasp-cli", args);
    if (!p.waitForFinished(timeoutMs)) {
        p.kill();
        p.waitForFinished();
    }
    return {p.exitCode(), p.readAllStandardOutput(), p.readAllStandardError()};
}

struct CliRun {
    int code = -1;
    QJsonObject json;
    QString err;
};

inline CliRun runCli(const QStringList& args, int timeoutMs = 60000) {
    const CliOutput o = runCliBytes(args, timeoutMs);
    return {o.code, o.json(), QString::fromUtf8(o.err)};
}

}  // namespace trigrasp::test
