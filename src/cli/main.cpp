// flypath: YAML camera keyframes to POV-Ray flythroughs.
// main() only parses arguments and turns errors into one message and one exit code.

#include <csignal>
#include <iostream>
#include <string>
#include <vector>

#include "cli/cli.h"
#include "cli/parse_errors.h"
#include "core/error.h"
#include "core/exit_status.h"
#include "core/huge_page_heap.h"
#include "core/interrupt_cleanup.h"
#include "core/messages.h"
#include "core/version.h"

int main(int argc, char** argv) {
    using flypath::ExitCode;
    // First of all: commands that read large manifests run on a huge-page heap
    // (core/huge_page_heap.h), which glibc decides as a program starts.
    flypath::restartWithHugePageHeap(argc, argv);
    // Before anything else: SIGINT and SIGTERM end every command within seconds,
    // leaving no temporaries (core/interrupt_cleanup.h).
    flypath::installInterruptHandling();
    CLI::App app{
        "flypath: turns a YAML file of camera keyframes into a rendered POV-Ray "
        "flythrough, interpolating orientations with SQUAD.\n"
        "Example: flypath render paths/flythrough.yaml -o out/flythrough",
        "flypath"};
    app.require_subcommand(1);
    app.set_version_flag(
        "--version", [] { return flypath::cli::versionText(); },
        "Print flypath's version, its build, and the versions of POV-Ray, "
        "OpenImageIO and yaml-cpp, and exit");

    flypath::cli::CommandRunner run;
    flypath::cli::Verbosity verbosity = flypath::cli::Verbosity::Normal;
    flypath::cli::addSampleCommand(app, run, verbosity);
    flypath::cli::addExportCommand(app, run, verbosity);
    flypath::cli::addImportCommand(app, run, verbosity);
    flypath::cli::addCheckCommand(app, run, verbosity);
    flypath::cli::addRenderCommand(app, run, verbosity);
    flypath::cli::addEmitCommand(app, run, verbosity);
    flypath::cli::addAssembleCommand(app, run, verbosity);
    flypath::cli::addCompareCommand(app, run, verbosity);
    flypath::cli::addStatusCommand(app, run, verbosity);
    flypath::cli::addFarmCommand(app, run, verbosity);
    flypath::cli::addFitCommand(app, run, verbosity);
    flypath::cli::addRetimeCommand(app, run, verbosity);
    for (CLI::App* command : app.get_subcommands({})) {
        flypath::cli::addVerbosityFlags(*command, verbosity);
        for (CLI::App* subcommand : command->get_subcommands({}))  // `farm slurm`
            flypath::cli::addVerbosityFlags(*subcommand, verbosity);
    }

    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        if (e.get_exit_code() == static_cast<int>(CLI::ExitCodes::Success))
            return app.exit(e);  // --help, --version
        // Usage errors read like every other error, with a did-you-mean.
        flypath::sayError(std::cerr) << flypath::cli::describeParseError(
                                            app, e, std::vector<std::string>(argv + 1, argv + argc))
                                     << '\n';
        return static_cast<int>(ExitCode::BadInput);
    }

    const int code = flypath::runReportingErrors(run, std::cerr);
    // A command that stopped on its own after SIGTERM exits as one the signal ended.
    if (code == static_cast<int>(ExitCode::Interrupted) && flypath::receivedInterrupt() == SIGTERM)
        return 128 + SIGTERM;
    return code;
}
