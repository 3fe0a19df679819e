#include "cli/cli.h"
#include "core/error.h"

namespace flypath::cli {

// Placeholder until the assemble command lands: it is registered so that --help
// lists it, and refuses to run.
void addAssembleCommand(CLI::App& app, CommandRunner& run) {
    CLI::App* cmd = app.add_subcommand("assemble", "(not yet available)");
    cmd->callback([&run] {
        run = []() -> int { throw Error(ExitCode::BadInput, "'assemble' is not implemented yet"); };
    });
}

}  // namespace flypath::cli
