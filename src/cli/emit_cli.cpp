#include "cli/cli.h"
#include "core/error.h"

namespace flypath::cli {

// Placeholder until the emit command lands: it is registered so that --help
// lists it, and refuses to run.
void addEmitCommand(CLI::App& app, CommandRunner& run) {
    CLI::App* cmd = app.add_subcommand("emit", "(not yet available)");
    cmd->callback([&run] {
        run = [] () -> int { throw Error(ExitCode::BadInput, "'emit' is not implemented yet"); };
    });
}

}  // namespace flypath::cli
