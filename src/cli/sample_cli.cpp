#include <iostream>
#include <memory>
#include <string>

#include "cli/cli.h"
#include "commands/sample_command.h"

namespace flypath::cli {

void addSampleCommand(CLI::App& app, CommandRunner& run, const Verbosity& verbosity) {
    struct Flags {
        SampleOptions options;
        double fps = 0.0;
    };
    auto flags = std::make_shared<Flags>();
    CLI::App* cmd = app.add_subcommand(
        "sample", "Print the camera pose of every frame of a path file, as CSV or JSON.");
    cmd->footer(
        "CSV columns: frame,time,px,py,pz,qw,qx,qy,qz,fov (17 significant digits; quaternion\n"
        "signs continuous from frame to frame, frame 0 with w >= 0).\n"
        "Example: flypath sample paths/orbit.yaml --orientation slerp --fps 30 > orbit.csv");
    cmd->add_option("PATH", flags->options.pathFile, "The path file (YAML)")->required();
    addOrientationOption(*cmd, flags->options.orientation,
                         "Orientation mode instead of the file's");
    cmd->add_option("--fps", flags->fps, "Frames per second instead of the file's")
        ->check(positiveFiniteNumber());
    addFramesOption(*cmd, flags->options.frames,
                    "Print only these frames' rows (as the whole sample prints them)");
    addChoiceOption(*cmd, "--format", flags->options.format, sampleFormatNames(),
                    "Output format: csv (default) or json");
    cmd->callback([&run, &verbosity, flags, cmd] {
        if (cmd->count("--fps") > 0)
            flags->options.fps = flags->fps;
        run = [&verbosity, flags] {
            flags->options.warnings = verbosity != Verbosity::Quiet;
            flags->options.describe = verbosity == Verbosity::Verbose;
            return runSample(flags->options, std::cout, std::cerr);
        };
    });
}

}  // namespace flypath::cli
