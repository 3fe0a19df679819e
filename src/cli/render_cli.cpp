#include <iostream>
#include <memory>

#include "cli/cli.h"
#include "commands/render_command.h"
#include "render/povray/povray.h"

namespace flypath::cli {

void addRenderCommand(CLI::App& app, CommandRunner& run, const Verbosity& verbosity) {
    CLI::App* cmd = app.add_subcommand(
        "render",
        "Render every frame of a path with POV-Ray, in parallel, resuming where it stopped.\n"
        "Example: flypath render paths/flythrough.yaml -o out/flythrough --quality final");
    auto options = std::make_shared<RenderCommandOptions>();
    auto noAssemble = std::make_shared<bool>(false);
    auto startNumber = std::make_shared<int>(0);

    cmd->add_option("PATH.yaml", options->pathFile, "The path file")->required();
    cmd->add_option("-o,--output", options->outDir,
                    "Output directory (default: out/<path file's name>)");
    addOrientationOption(*cmd, options->orientation, "Orientation mode, overriding the path's");
    cmd->add_option("-j,--jobs", options->render.jobs,
                    "povray processes rendering at once (default: 8 per core, measured: POV-Ray "
                    "idles while it polls);\none that has written its frame and only shuts down "
                    "does not count")
        ->check(wholeNumberFrom(0));
    addThreadsOption(*cmd, options->render.threadsPerProcess);
    cmd->add_option("--chunk-frames", options->render.chunkFrames,
                    "Frames one povray process renders in a run (default: chosen from the "
                    "frame count, the cores and the measured frame time; 1: one process per "
                    "frame)")
        ->check(wholeNumberFrom(1));
    addFramesOption(*cmd, options->frames, "Frames to render");
    cmd->add_option("--chunk-size", options->chunkSize,
                    "Render only one run of N frames of the selection (the last run cut short), "
                    "the one --chunk-index names; a chunked render does not assemble")
        ->check(wholeNumberFrom(1));
    cmd->add_option("--chunk-index", options->chunkIndex,
                    "Which run of --chunk-size frames, from 0 (default: $SLURM_ARRAY_TASK_ID); "
                    "an index past the end renders nothing and exits 0")
        ->check(wholeNumberFrom(0));
    cmd->add_option("--size", options->size, "Image size WxH, overriding the path's");
    addChoiceOption(*cmd, "--quality", options->render.quality, renderQualityNames(),
                    "preview (no antialiasing) or final");
    cmd->add_flag("--force", options->render.force, "Render every frame, changed or not");
    cmd->add_flag("--fail-fast", options->render.failFast, "Stop at the first failed frame");
    addKeepGoingFlag(*cmd, options->render.keepGoing);
    addDofSamplesOption(*cmd, options->render.dofSamples);
    addTimeoutOption(*cmd, options->render.frameTimeoutSeconds);
    addProgressOption(*cmd, options->progress);
    cmd->add_flag("--no-assemble", *noAssemble, "Do not run `flypath assemble` afterwards");
    cmd->add_flag("--lock-free-manifest", options->render.lockFreeManifest,
                  "Record finished frames in this run's own OUTDIR/manifest.d fragment, without "
                  "flock (NFS mounted with nolock or local_lock)");
    addStartNumberOption(*cmd, *startNumber);
    addCrfOption(*cmd, options->crf);
    addPovrayOption(*cmd, options->render.povray);

    addRendererOptions(*cmd, options->renderer, options->blender);

    auto clearance = std::make_shared<ClearanceCheckOptions>();
    addClearanceOptions(*cmd, *clearance,
                        "before rendering, report every run closer than D scene units (the "
                        "render goes on) and draw the curve on the report page");

    auto noReport = std::make_shared<bool>(false);
    cmd->add_flag("--no-report", *noReport,
                  "Do not write the report page OUTDIR/index.html (frames, motion, map)");

    cmd->callback([&run, &verbosity, options, noAssemble, noReport, startNumber, clearance, cmd] {
        options->clearance = clearanceRequested(*cmd, *clearance, verbosity);
        run = [&out = std::cout, &err = std::cerr, &verbosity, options, noAssemble, noReport,
               startNumber]() -> int {
            options->assemble = !*noAssemble;
            options->report = !*noReport;
            options->render.naming = FrameNaming{4, *startNumber};
            // --progress, when given, wins over --quiet and --verbose.
            if (!options->progress && verbosity == Verbosity::Quiet)
                options->progress = ProgressStyle::Quiet;
            if (!options->progress && verbosity == Verbosity::Verbose)
                options->progress = ProgressStyle::Lines;
            return runRender(*options, out, err);
        };
    });
}

}  // namespace flypath::cli
