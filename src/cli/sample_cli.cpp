#include "cli/cli.h"
#include "core/error.h"

namespace flypath::cli {

// Placeholder until the sample command lands: it is registered so that --help
// lists it, and refuses to run.
void addSampleCommand(CLI::App& app, CommandRunner& run) {
    CLI::App* cmd = app.add_subcommand("sample", "(not yet available)");
    cmd->callback([&run] {
        run = [] () -> int { throw Error(ExitCode::BadInput, "'sample' is not implemented yet"); };
    });
}

}  // namespace flypath::cli
