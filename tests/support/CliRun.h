// Runs build/bin/trigrasp-cli with ARGS and keeps what it said: its exit
// status, its standard output read as one JSON object, its standard error.
#pragma once

#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QString>
#include <QStringList>

namespace trigrasp::test {

struct CliRun {
    int code = -1;
    QJsonObject json;
    QString err;
};

inline CliRun runCli(const QStringList& args, int timeoutMs = 60000) {
    QProcess p;
    p.start(QString(TRIGRASP_BINARY_DIR) + "/bin/trigrasp-cli", args);
    p.waitForFinished(timeoutMs);
    CliRun r;
    r.code = p.exitCode();
    r.json = QJsonDocument::fromJson(p.readAllStandardOutput()).object();
    r.err = QString::fromUtf8(p.readAllStandardError());
    return r;
}

}  // namespace trigrasp::test
