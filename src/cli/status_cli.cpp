#include <iostream>
#include <memory>

#include "cli/cli.h"
#include "commands/status_command.h"

namespace flypath::cli {

void addStatusCommand(CLI::App& app, CommandRunner& run, const Verbosity& verbosity) {
    CLI::App* cmd = app.add_subcommand(
        "status",
        "Which frames of an OUTDIR are done, missing or stale (rendered from inputs that have "
        "changed since), and which chunks are incomplete when `flypath farm` made it. It checks "
        "what the OUTDIR's manifest records (path, orientation, size, quality, selection). "
        "Exits 0 when every frame is done, 1 when not.\n"
        "Example: flypath status out/flythrough --json");
    auto options = std::make_shared<StatusCommandOptions>();
    cmd->add_option("OUTDIR", options->outDir, "The output directory")->required();
    cmd->add_flag("--json", options->json, "Print the status as JSON");
    cmd->add_option("--path", options->pathFile,
                    "The path file, instead of the one the OUTDIR's manifest records (needed "
                    "only when it records none: lock-free runs)");
    cmd->add_flag("--full", options->full,
                  "Decode every frame to check it is whole, also those whose file has the "
                  "size, mtime and inode the manifest recorded when it was checked (which are "
                  "otherwise trusted: docs/rendering.md)");
    cmd->add_flag("--incomplete-chunks", options->incompleteChunks,
                  "Print only the incomplete chunks' indices, comma-separated, as `sbatch "
                  "--array` takes them (resubmit.sh)");
    // A farm OUTDIR's farm/render.yaml holds these; a rendered one's manifest does not.
    addPovrayOption(*cmd, options->povray)
        ->description(
            "The povray program the OUTDIR was rendered with (status never runs one a file "
            "in OUTDIR names: farm/render.yaml's is a record)");
    addRendererOptions(*cmd, options->renderer, options->blender);
    cmd->callback([&run, &verbosity, options] {
        run = [&verbosity, options]() -> int {
            options->quiet = verbosity == Verbosity::Quiet;
            options->verbose = verbosity == Verbosity::Verbose;
            return runStatus(*options, std::cout, std::cerr);
        };
    });
}

}  // namespace flypath::cli
