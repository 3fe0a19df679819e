#include <iostream>
#include <memory>

#include "cli/cli.h"
#include "commands/render_command.h"
#include "render/povray.h"

namespace flypath::cli {
namespace {

/// `--progress`: no value (auto) lets runRender pick a bar on a terminal, else lines.
const EnumNames<std::optional<ProgressStyle>>& progressNames() {
    static const EnumNames<std::optional<ProgressStyle>> names{{std::nullopt, "auto"},
                                                               {ProgressStyle::Bar, "bar"},
                                                               {ProgressStyle::Lines, "lines"},
                                                               {ProgressStyle::Quiet, "none"}};
    return names;
}

}  // namespace

void addRenderCommand(CLI::App& app, CommandRunner& run) {
    CLI::App* cmd = app.add_subcommand(
        "render",
        "Render every frame of a path with POV-Ray, in parallel, resuming where it stopped.\n"
        "Example: flypath render paths/flythrough.yaml -o out/flythrough --quality final");
    auto options = std::make_shared<RenderCommandOptions>();
    auto noAssemble = std::make_shared<bool>(false);

    cmd->add_option("PATH.yaml", options->pathFile, "The path file")->required();
    cmd->add_option("-o,--output", options->outDir,
                    "Output directory (default: out/<path file's name>)");
    addOrientationOption(*cmd, options->orientation, "Orientation mode, overriding the path's");
    cmd->add_option("-j,--jobs", options->render.jobs,
                    "povray processes rendering at once (default: 8 per core, measured: POV-Ray "
                    "idles while it polls);\none that has written its frame and only shuts down "
                    "does not count")
        ->check(wholeNumberFrom(0));
    cmd->add_option("--threads", options->render.threadsPerProcess,
                    "Render threads per povray process (+WT)")
        ->check(wholeNumberFrom(1))
        ->capture_default_str();
    cmd->add_option("--frames", options->frames,
                    "Frames to render, 0-based and inclusive: 0-99, 0-99x2, 5,9,20-30")
        ->check(nonEmptyText());
    cmd->add_option("--size", options->size, "Image size WxH, overriding the path's");
    addChoiceOption(*cmd, "--quality", options->render.quality, renderQualityNames(),
                    "preview (no antialiasing) or final");
    cmd->add_flag("--force", options->render.force, "Render every frame, changed or not");
    cmd->add_flag("--fail-fast", options->render.failFast, "Stop at the first failed frame");
    cmd->add_option("--timeout", options->render.frameTimeoutSeconds,
                    "Seconds one frame may take before it is stopped (0: no limit)")
        ->check(secondsUpTo(1e6))
        ->capture_default_str();
    addChoiceOption(*cmd, "--progress", options->progress, progressNames(),
                    "auto (a bar on a terminal, else one line per frame), bar, lines or none");
    cmd->add_flag("--no-assemble", *noAssemble, "Do not run `flypath assemble` afterwards");
    auto noReport = std::make_shared<bool>(false);
    cmd->add_flag("--no-report", *noReport,
                  "Do not write the report page OUTDIR/index.html (frames, motion, map)");
    cmd->add_option("--povray", options->render.povray,
                    "The povray program: a name on PATH or a path")
        ->capture_default_str();

    cmd->callback([&run, options, noAssemble, noReport] {
        run = [&out = std::cout, &err = std::cerr, options, noAssemble, noReport]() -> int {
            options->assemble = !*noAssemble;
            options->report = !*noReport;
            return runRender(*options, out, err);
        };
    });
}

}  // namespace flypath::cli
