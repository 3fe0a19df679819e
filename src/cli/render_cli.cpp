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
    cmd->add_option("--chunk-frames", options->render.chunkFrames,
                    "Frames one povray process renders in a run (default: chosen from the "
                    "frame count, the cores and the measured frame time; 1: one process per "
                    "frame)")
        ->check(wholeNumberFrom(1));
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
    cmd->add_option("--povray", options->render.povray,
                    "The povray program: a name on PATH or a path")
        ->capture_default_str();

    addChoiceOption(*cmd, "--renderer", options->renderer, rendererNames(),
                    "povray or blender, for a path whose scene names both (default: the one it "
                    "names, POV-Ray when both)");
    cmd->add_option("--blender", options->blender.program,
                    "The Blender program, for a .blend scene")
        ->capture_default_str();
    addChoiceOption(*cmd, "--engine", options->blender.engine, blenderEngineNames(),
                    "Blender's render engine");
    cmd->add_option("--samples", options->blender.samples, "Render samples for eevee and cycles")
        ->check(wholeNumberFrom(1))
        ->capture_default_str();

    cmd->callback([&run, options, noAssemble] {
        run = [&out = std::cout, &err = std::cerr, options, noAssemble]() -> int {
            options->assemble = !*noAssemble;
            return runRender(*options, out, err);
        };
    });
}

}  // namespace flypath::cli
