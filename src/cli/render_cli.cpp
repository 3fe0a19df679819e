#include "cli/cli.h"
#include "core/error.h"

namespace flypath::cli {

// Placeholder until the render command lands: it is registered so that --help
// lists it, and refuses to run.
void addRenderCommand(CLI::App& app, CommandRunner& run) {
    CLI::App* cmd = app.add_subcommand("render", "(not yet available)");
    cmd->callback([&run] {
        run = [] () -> int { throw Error(ExitCode::BadInput, "'render' is not implemented yet"); };
    });
}

}  // namespace flypath::cli
