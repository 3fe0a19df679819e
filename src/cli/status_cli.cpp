#include <iostream>
#include <memory>

#include "cli/cli.h"
#include "commands/status_command.h"

namespace flypath::cli {

void addStatusCommand(CLI::App& app, CommandRunner& run, const Verbosity& verbosity) {
    CLI::App* cmd = app.add_subcommand(
        "status",
        "Which frames of an OUTDIR are done, missing or stale (rendered from inputs that have "
        "changed since), and which chunks are incomplete when `flypath farm` made it. Exits 0 "
        "when every frame is done, 1 when not.\n"
        "Example: flypath status out/flythrough --json");
    auto options = std::make_shared<StatusCommandOptions>();
    cmd->add_option("OUTDIR", options->outDir, "The output directory")->required();
    cmd->add_flag("--json", options->json, "Print the status as JSON");
    cmd->add_option("--path", options->pathFile,
                    "The path file, for an OUTDIR that `flypath farm` did not make");
    cmd->add_flag("--incomplete-chunks", options->incompleteChunks,
                  "Print only the incomplete chunks' indices, comma-separated, as `sbatch "
                  "--array` takes them (resubmit.sh)");
    cmd->callback([&run, &verbosity, options] {
        run = [&verbosity, options]() -> int {
            std::ostream discarded(nullptr);  // --quiet: the exit code alone says it
            return runStatus(*options, verbosity == Verbosity::Quiet ? discarded : std::cout,
                             std::cerr);
        };
    });
}

}  // namespace flypath::cli
