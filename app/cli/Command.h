// Subcommands of trigrasp-cli register themselves here: one file per
// subcommand (cmd_NAME.cpp), each with a static CommandRegistration.
#pragma once

#include <QStringList>
#include <functional>

namespace trigrasp::cli {

/// Exit statuses shared by every subcommand.
enum ExitCode { kOk = 0, kFailure = 1, kBadInput = 2 };

struct Command {
    const char* name;
    const char* summary;                              ///< one line for --help
    std::function<int(const QStringList& args)> run;  ///< args after the subcommand name
};

struct CommandRegistration {
    explicit CommandRegistration(Command c);
};

const std::vector<Command>& commands();

}  // namespace trigrasp::cli
