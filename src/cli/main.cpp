// flypath: YAML camera keyframes to POV-Ray flythroughs.
// main() only parses arguments and turns errors into one message and one exit code.

#include <iostream>
#include <string>

#include "cli/cli.h"
#include "core/error.h"
#include "core/exit_status.h"
#include "core/version.h"

int main(int argc, char** argv) {
    using flypath::ExitCode;
    CLI::App app{
        "flypath: turns a YAML file of camera keyframes into a rendered POV-Ray "
        "flythrough, interpolating orientations with SQUAD.\n"
        "Example: flypath render paths/flythrough.yaml -o out/flythrough",
        "flypath"};
    app.require_subcommand(1);
    app.set_version_flag("--version", std::string("flypath ") + flypath::kVersion);

    flypath::cli::CommandRunner run;
    flypath::cli::addSampleCommand(app, run);
    flypath::cli::addExportCommand(app, run);
    flypath::cli::addImportCommand(app, run);
    flypath::cli::addCheckCommand(app, run);
    flypath::cli::addRenderCommand(app, run);
    flypath::cli::addEmitCommand(app, run);
    flypath::cli::addAssembleCommand(app, run);
    flypath::cli::addCompareCommand(app, run);

    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        const int printed = app.exit(e);  // prints help, version or the parse error
        return printed == 0 ? 0 : static_cast<int>(ExitCode::BadInput);
    }

    return flypath::runReportingErrors(run, std::cerr);
}
