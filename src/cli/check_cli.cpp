#include "cli/cli.h"
#include "core/error.h"

namespace flypath::cli {

// Placeholder until the check command lands: it is registered so that --help
// lists it, and refuses to run.
void addCheckCommand(CLI::App& app, CommandRunner& run) {
    CLI::App* cmd = app.add_subcommand("check", "(not yet available)");
    cmd->callback([&run] {
        run = [] () -> int { throw Error(ExitCode::BadInput, "'check' is not implemented yet"); };
    });
}

}  // namespace flypath::cli
