#include "cli/cli.h"
#include "core/error.h"

namespace flypath::cli {

// Placeholder until the compare command lands: it is registered so that --help
// lists it, and refuses to run.
void addCompareCommand(CLI::App& app, CommandRunner& run) {
    CLI::App* cmd = app.add_subcommand("compare", "(not yet available)");
    cmd->callback([&run] {
        run = []() -> int { throw Error(ExitCode::BadInput, "'compare' is not implemented yet"); };
    });
}

}  // namespace flypath::cli
