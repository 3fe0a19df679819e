#include <filesystem>
#include <iostream>
#include <memory>
#include <system_error>

#include "cli/cli.h"
#include "commands/farm_command.h"
#include "render/povray/povray.h"

namespace flypath::cli {

void addFarmCommand(CLI::App& app, CommandRunner& run, const Verbosity& verbosity) {
    CLI::App* farm = app.add_subcommand(
        "farm", "Write the job files that render a path on a render farm (Slurm).");
    farm->require_subcommand(1);
    CLI::App* cmd = farm->add_subcommand(
        "slurm",
        "Write OUTDIR/farm/: a Slurm job array with one task per chunk of frames "
        "(render.sbatch), an assemble job that runs after every task succeeded "
        "(assemble.sbatch), submit.sh, and resubmit.sh for the chunks that failed.\n"
        "Example: flypath farm slurm paths/flythrough.yaml -o /shared/fly --chunk-size 24 "
        "--max-running 8 --cpus-per-task 4 --submit");
    auto options = std::make_shared<FarmCommandOptions>();
    FarmSettings& settings = options->settings;

    cmd->add_option("PATH.yaml", settings.pathFile, "The path file")->required();
    cmd->add_option("-o,--output", options->outDir,
                    "Output directory, on a filesystem every node shares (default: "
                    "out/<path file's name>)");
    cmd->add_option("--chunk-size", settings.chunkSize,
                    "Frames per array task; a task should take minutes (Slurm spends about a "
                    "second per task)")
        ->required()
        ->check(wholeNumberFrom(1));
    cmd->add_option("--max-running", options->maxRunning,
                    "At most this many tasks at once (the array's %M)")
        ->check(wholeNumberFrom(1));
    cmd->add_option("--partition", options->partition, "Slurm partition (default: the cluster's)");
    cmd->add_option("--time", options->time, "Time limit per task, as sbatch takes it (1:00:00)");
    cmd->add_option("--cpus-per-task", options->cpusPerTask,
                    "CPUs per task; each task runs 8 povray processes per CPU")
        ->check(wholeNumberFrom(1));
    cmd->add_flag("--submit", options->submit, "Run submit.sh and print the job ids");
    cmd->add_flag("--lock-free-manifest", options->lockFreeManifest,
                  "Tasks record their frames in manifest fragments, without flock (for NFS "
                  "mounted with nolock or local_lock)");
    addOrientationOption(*cmd, settings.orientation, "Orientation mode, overriding the path's");
    cmd->add_option("--frames", settings.frames,
                    "Frames to render, 0-based and inclusive: 0-99, 0-99x2, 5,9,20-30")
        ->check(nonEmptyText());
    cmd->add_option("--size", settings.size, "Image size WxH, overriding the path's");
    addChoiceOption(*cmd, "--quality", settings.quality, renderQualityNames(),
                    "preview (no antialiasing) or final");
    cmd->add_option("--threads", options->threadsPerProcess,
                    "Render threads per povray process (+WT)")
        ->check(wholeNumberFrom(1))
        ->capture_default_str();
    cmd->add_option("--timeout", options->frameTimeoutSeconds,
                    "Seconds one frame may take before it is stopped (0: no limit)")
        ->check(secondsUpTo(1e6))
        ->capture_default_str();
    cmd->add_option("--povray", settings.povray,
                    "The povray program on the nodes: a name on PATH or a path")
        ->capture_default_str();
    addRendererOptions(*cmd, settings.renderer, settings.blender);

    cmd->callback([&run, &verbosity, options] {
        run = [&verbosity, options]() -> int {
            options->quiet = verbosity == Verbosity::Quiet;
            options->verbose = verbosity == Verbosity::Verbose;
            std::error_code ec;
            options->flypath = std::filesystem::read_symlink("/proc/self/exe", ec);
            if (ec)
                options->flypath = "flypath";
            return runFarmSlurm(*options, std::cout, std::cerr);
        };
    });
}

}  // namespace flypath::cli
