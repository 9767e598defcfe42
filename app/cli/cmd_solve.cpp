// trigrasp-cli solve: trigrasp.problem/1 in, trigrasp.solution/1 out.
#include "Command.h"
#include "SolveJson.h"

#include <QFile>
#include <QSaveFile>
#include <QJsonDocument>
#include <cstdio>

namespace trigrasp::cli {
namespace {

const char* kUsage =
    "Usage: trigrasp-cli solve --input FILE|- [--output FILE|-]\n"
    "Reads a trigrasp.problem/1 document and writes its trigrasp.solution/1.\n"
    "Exit 0 on success (an infeasible grasp included), 2 on bad input: one line\n"
    "on stderr naming the field (unknown or repeated keys, NaN/Infinity and\n"
    "numbers beyond a double's range are bad input too; see docs/cli.md).\n";

int badInput(const QString& message) {
    std::fprintf(stderr, "trigrasp-cli solve: %s\n", qPrintable(QString(message).replace('\n', ' ')));
    return kBadInput;
}

bool readAll(const QString& path, QByteArray& out) {
    QFile f;
    const bool ok = path == "-" ? f.open(stdin, QIODevice::ReadOnly) : (f.setFileName(path), f.open(QIODevice::ReadOnly));
    if (!ok) return false;
    out = f.readAll();
    return true;
}

// A file is replaced whole or not at all (QSaveFile writes beside it and
// renames on commit): a full disk leaves the previous solution, not half of
// a new one.
bool writeAll(const QString& path, const QByteArray& data) {
    if (path == "-") {
        QFile f;
        return f.open(stdout, QIODevice::WriteOnly) && f.write(data) == data.size() && f.flush();
    }
    QSaveFile f(path);
    return f.open(QIODevice::WriteOnly) && f.write(data) == data.size() && f.commit();
}

int run(const QStringList& args) {
    QString input, output = "-";
    for (qsizetype i = 0; i < args.size(); ++i) {
        if (args[i] == "--help" || args[i] == "-h") { std::fputs(kUsage, stdout); return kOk; }
        const bool isInput = args[i] == "--input";
        if ((isInput || args[i] == "--output") && i + 1 < args.size()) {
            (isInput ? input : output) = args[i + 1];
            ++i;
        } else return badInput("unexpected argument '" + args[i] + "'; expected --input FILE|- [--output FILE|-]");
    }
    if (input.isEmpty()) return badInput("--input: missing; expected a file name or -");
    QByteArray text;
    if (!readAll(input, text)) return badInput("--input: expected a readable file, got '" + input + "'");
    QByteArray result;
    try {
        result = QJsonDocument(solveProblem(parseProblem(text))).toJson(QJsonDocument::Indented);
    } catch (const grasp::InputError& e) {
        return badInput(QString::fromStdString(e.what()));
    }
    if (!writeAll(output, result)) {
        std::fprintf(stderr, "trigrasp-cli solve: --output: cannot write '%s'\n", qPrintable(output));
        return kFailure;
    }
    return kOk;
}

const CommandRegistration kRegistration{{"solve", "solve a trigrasp.problem/1 file (JSON in, JSON out)", run}};

}  // namespace
}  // namespace trigrasp::cli
