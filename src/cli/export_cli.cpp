#include <iostream>
#include <memory>

#include "cli/cli.h"
#include "commands/export_command.h"

namespace flypath::cli {

void addExportCommand(CLI::App& app, CommandRunner& run, const Verbosity& verbosity) {
    struct Flags {
        ExportOptions options;
        double fps = 0.0;
    };
    auto flags = std::make_shared<Flags>();
    CLI::App* cmd = app.add_subcommand(
        "export", "Write the sampled camera for Blender (a Python script), Nuke (.chan) or glTF.");
    cmd->footer(
        "blender: `blender -b [SCENE.blend] --python FILE [-- --save OUT.blend]` keys the\n"
        "camera 'flypath_camera' on every frame. chan and gltf: see the notes printed.\n"
        "Example: flypath export paths/flythrough.yaml --format blender -o camera.py");
    cmd->add_option("PATH.yaml", flags->options.pathFile, "The path file")->required();
    addChoiceOption(*cmd, "--format", flags->options.format, exportFormatNames(),
                    "What to write: blender, chan or gltf")
        ->required();
    cmd->add_option("-o,--output", flags->options.output, "The file to write")
        ->required()
        ->check(nonEmptyText());
    addOrientationOption(*cmd, flags->options.orientation,
                         "Orientation mode instead of the file's");
    cmd->add_option("--fps", flags->fps, "Frames per second instead of the file's")
        ->check(positiveFiniteNumber());
    cmd->add_option("--frame-offset", flags->options.frameOffset,
                    "flypath frame i becomes frame i + K (default 0, so file names match)")
        ->check(wholeNumberFrom(0, 1048574));
    cmd->callback([&run, &verbosity, flags, cmd] {
        if (cmd->count("--fps") > 0)
            flags->options.fps = flags->fps;
        run = [&verbosity, flags] {
            std::ostream discarded(nullptr);  // --quiet: no "wrote" line or hints
            return runExport(flags->options, verbosity == Verbosity::Quiet ? discarded : std::cout,
                             std::cerr);
        };
    });
}

}  // namespace flypath::cli
