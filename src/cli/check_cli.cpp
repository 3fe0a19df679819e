#include <iostream>
#include <memory>

#include "cli/cli.h"
#include "commands/check_command.h"

namespace flypath::cli {

void addCheckCommand(CLI::App& app, CommandRunner& run, const Verbosity& verbosity) {
    auto options = std::make_shared<CheckOptions>();
    auto clearance = std::make_shared<ClearanceCheckOptions>();
    CLI::App* cmd = app.add_subcommand(
        "check",
        "Validate a path file; print each segment's duration, turn and peak angular speed under "
        "every orientation mode, its on-screen speed (judder), any span over the comfort "
        "limits, and the warnings. Exit 0 clean, 1 warnings, 2 errors.");
    cmd->footer(
        "Example: flypath check paths/flythrough.yaml --max-angular-speed 60\n"
        "         flypath check paths/flythrough.yaml --clearance 0.3 --clearance-csv c.csv");
    cmd->add_option("PATH", options->pathFile, "The path file (YAML)")->required();
    cmd->add_option("--plot", options->plotFile,
                    "Also write a top-down map of the path (x-z from above: positions, view "
                    "directions, numbered keys) to this PNG, without rendering")
        ->check(nonEmptyText());
    cmd->add_flag("--wide", options->wide,
                  "Show every orientation mode's column (by default the table fits 100 columns)");
    addLimitOptions(*cmd, options->limits);
    addClearanceOptions(*cmd, *clearance, "report every run closer than D scene units (exit 1)");
    addPovrayOption(*cmd, clearance->povray);
    addBlenderOption(*cmd, clearance->blender);
    addRendererChoiceOption(*cmd, clearance->renderer);
    cmd->callback([&run, &verbosity, options, clearance, cmd] {
        options->clearance = clearanceRequested(*cmd, *clearance, verbosity);
        run = [&verbosity, options] {
            options->table = verbosity != Verbosity::Quiet;
            options->wide = options->wide || verbosity == Verbosity::Verbose;
            return runCheck(*options, std::cout, std::cerr);
        };
    });
}

}  // namespace flypath::cli
