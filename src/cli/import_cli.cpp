#include <iostream>
#include <memory>

#include "cli/cli.h"
#include "commands/import_command.h"

namespace flypath::cli {

void addImportCommand(CLI::App& app, CommandRunner& run, const Verbosity& verbosity) {
    auto options = std::make_shared<ImportOptions>();
    CLI::App* cmd = app.add_subcommand(
        "import", "Read an animated Blender camera into a path file (runs Blender headless).");
    cmd->footer(
        "Keys at the camera's keyframes in POV-Ray's frame; what a path cannot carry (easing,\n"
        "lens-linear zooms, parents) is a warning with the measured deviation.\n"
        "Example: flypath import shot.blend --camera Camera -o paths/shot.yaml");
    cmd->add_option("SCENE.blend", options->scene, "The Blender file")->required();
    cmd->add_option("-o,--output", options->output, "The path file to write")
        ->required()
        ->check(nonEmptyText());
    cmd->add_option("--camera", options->camera,
                    "The camera object (default: the scene's camera, or its only one)")
        ->check(nonEmptyText());
    cmd->add_flag("--every-frame", options->everyFrame,
                  "One key per frame (exact under slerp and linear)");
    cmd->add_option("--blender", options->blender, "The Blender program")->capture_default_str();
    cmd->callback([&run, &verbosity, options] {
        run = [&verbosity, options] {
            std::ostream discarded(nullptr);  // --quiet: no "wrote" line
            return runImport(*options, verbosity == Verbosity::Quiet ? discarded : std::cout,
                             std::cerr);
        };
    });
}

}  // namespace flypath::cli
