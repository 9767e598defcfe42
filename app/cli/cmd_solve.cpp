// trigrasp-cli solve: trigrasp.problem/1 in, trigrasp.solution/1 out.
#include <QFile>
#include <QFileInfo>
#include <QJsonDocument>
#include <QSaveFile>
#include <cstdio>
#include <memory>
#include <optional>

#include "Command.h"
#include "problem/Solution.h"

namespace trigrasp::cli {
namespace {

using problem::parseProblem;
using problem::Problem;
using problem::writeSolution;

const char* kUsage =
    "Usage: trigrasp-cli solve --input FILE|- [--output FILE|-]\n"
    "Reads a trigrasp.problem/1 document and writes its trigrasp.solution/1.\n"
    "Exit 0 on success (an infeasible grasp included), 2 on bad input: one line\n"
    "on stderr naming the field (unknown or repeated keys, NaN/Infinity and\n"
    "numbers beyond a double's range are bad input too; see docs/cli.md).\n";

int badInput(const QString& message) {
    std::fprintf(stderr, "trigrasp-cli solve: %s\n",
                 qPrintable(QString(message).replace('\n', ' ')));
    return kBadInput;
}

bool readAll(const QString& path, QByteArray& out) {
    QFile f;
    const bool ok = path == "-" ? f.open(stdin, QIODevice::ReadOnly)
                                : (f.setFileName(path), f.open(QIODevice::ReadOnly));
    if (!ok) return false;
    out = f.readAll();
    return true;
}

// A file is replaced whole or not at all (QSaveFile writes beside it and
// renames on commit): a full disk leaves the previous solution, not half of
// a new one. A path that names something else than a file (a device such as
// /dev/null, a FIFO, a shell's /dev/fd/63) is written to, never replaced:
// renaming over it would put a regular file in place of /dev/null. The
// solution is written as it is computed, a step at a time.
bool writeSolutionTo(const QString& path, const Problem& problem,
                     const grasp::GraspTracker& tracker, QString& error) {
    const QFileInfo info(path);
    std::unique_ptr<QFileDevice> out;
    if (path == "-" || (info.exists() && !info.isFile() && !info.isDir())) {
        auto plain = std::make_unique<QFile>(path);
        const bool open = path == "-" ? plain->open(stdout, QIODevice::WriteOnly)
                                      : plain->open(QIODevice::WriteOnly);
        if (!open) {
            error = plain->errorString();
            return false;
        }
        out = std::move(plain);
    } else {
        auto file = std::make_unique<QSaveFile>(path);
        if (!file->open(QIODevice::WriteOnly)) {
            error = file->errorString();
            return false;
        }
        out = std::move(file);
    }
    const bool written = writeSolution(problem, tracker, [&](const QByteArray& piece) {
        return out->write(piece) == piece.size();
    });
    auto* save = qobject_cast<QSaveFile*>(out.get());
    const bool ok = written && (save ? save->commit() : out->flush());
    if (!ok) error = out->errorString();
    if (!ok && save) save->cancelWriting();
    return ok;
}

int run(const QStringList& args) {
    QString input, output = "-";
    bool inputSeen = false, outputSeen = false;
    for (qsizetype i = 0; i < args.size(); ++i) {
        if (args[i] == "--help" || args[i] == "-h") {
            std::fputs(kUsage, stdout);
            return kOk;
        }
        const bool isInput = args[i] == "--input";
        if ((isInput || args[i] == "--output") && i + 1 < args.size()) {
            // Given twice, one of the two would be dropped without a word.
            bool& seen = isInput ? inputSeen : outputSeen;
            if (seen) return badInput(args[i] + ": given twice; expected it once");
            seen = true;
            (isInput ? input : output) = args[i + 1];
            if ((isInput ? input : output).isEmpty())
                return badInput(args[i] + ": expected a file name or -, got an empty name");
            ++i;
        } else
            return badInput("unexpected argument '" + args[i] +
                            "'; expected --input FILE|- [--output FILE|-]");
    }
    if (input.isEmpty()) return badInput("--input: missing; expected a file name or -");
    QByteArray text;
    if (!readAll(input, text))
        return badInput("--input: expected a readable file, got '" + input + "'");
    Problem problem;
    std::optional<grasp::GraspTracker> tracker;
    try {
        problem = parseProblem(text);
        text.clear();
        text.squeeze();
        tracker.emplace(problem.spec);  // a bad spec is bad input, before any output
    } catch (const grasp::InputError& e) {
        return badInput(QString::fromStdString(e.what()));
    }
    QString error;
    if (!writeSolutionTo(output, problem, *tracker, error)) {
        std::fprintf(stderr, "trigrasp-cli solve: --output: cannot write '%s': %s\n",
                     qPrintable(output), qPrintable(error));
        return kFailure;
    }
    return kOk;
}

const CommandRegistration kRegistration{
    {"solve", "solve a trigrasp.problem/1 file (JSON in, JSON out)", run}};

}  // namespace
}  // namespace trigrasp::cli
