// trigrasp-cli: the scripting interface to the TriGrasp libraries.
#include <QCoreApplication>
#include <QTextStream>
#include <algorithm>
#include <cstdio>
#include <vector>

#include "Command.h"

namespace trigrasp::cli {

static std::vector<Command>& registry() {
    static std::vector<Command> r;
    return r;
}

CommandRegistration::CommandRegistration(Command c) { registry().push_back(std::move(c)); }

const std::vector<Command>& commands() { return registry(); }

}  // namespace trigrasp::cli

namespace {

void printUsage(FILE* out) {
    std::fprintf(out, "Usage: trigrasp-cli COMMAND [OPTIONS]\n\nCommands:\n");
    auto sorted = trigrasp::cli::commands();
    std::sort(sorted.begin(), sorted.end(),
              [](const auto& a, const auto& b) { return std::string(a.name) < b.name; });
    for (const auto& c : sorted) std::fprintf(out, "  %-10s %s\n", c.name, c.summary);
    std::fprintf(out, "\nRun 'trigrasp-cli COMMAND --help' for a command's options.\n");
}

}  // namespace

int main(int argc, char** argv) {
    QCoreApplication app(argc, argv);
    QCoreApplication::setApplicationName("trigrasp-cli");
    QStringList args = QCoreApplication::arguments();
    args.removeFirst();
    if (args.isEmpty()) {
        printUsage(stderr);
        return trigrasp::cli::kBadInput;
    }
    const QString name = args.takeFirst();
    if (name == "--help" || name == "-h" || name == "help") {
        printUsage(stdout);
        return trigrasp::cli::kOk;
    }
    for (const auto& c : trigrasp::cli::commands())
        if (name == QLatin1String(c.name)) return c.run(args);
    std::fprintf(stderr,
                 "trigrasp-cli: unknown command '%s'; run 'trigrasp-cli --help' for the list\n",
                 qPrintable(name));
    return trigrasp::cli::kBadInput;
}
