#include <iostream>
#include <memory>

#include <unistd.h>

#include "cli/cli.h"
#include "core/error.h"
#include "image_commands/compare_command.h"
#include "image_module/image_module.h"
#include "path/suggest.h"
#include "render/frame_spec.h"
#include "render/mode_renderer.h"
#include "render/povray/povray.h"

namespace flypath::cli {

void addCompareCommand(CLI::App& app, CommandRunner& run, const Verbosity& verbosity) {
    CLI::App* cmd = app.add_subcommand(
        "compare",
        "Render one path under several orientation modes and compare them: side-by-side frames\n"
        "with difference heat maps, a GIF/MP4/contact sheet, and a motion report (CSV, plots,\n"
        "summary table), all on one page: OUTDIR/report/index.html.\n"
        "Example: flypath compare paths/gimbal.yaml --modes squad,euler,slerp -o "
        "out/gimbal-compare");
    auto options = std::make_shared<CompareOptions>();
    auto render = std::make_shared<RenderOptions>();
    auto size = std::make_shared<std::string>();
    // One text split here rather than CLI11's delimiter, which drops empty
    // items ("squad,,euler") and lets "--modes ," take the next option.
    auto modes = std::make_shared<std::string>("squad,euler");
    auto progress = std::make_shared<std::optional<ProgressStyle>>();

    cmd->add_option("PATH.yaml", options->pathFile, "The path file")->required();
    cmd->add_option("--modes", *modes,
                    "Orientation modes, comma-separated, of " +
                        joinNames(orientationModeNames().names()) +
                        "; the first is the reference for deviations and heat maps")
        ->check(commaSeparatedItems())
        ->capture_default_str();
    cmd->add_option("-o,--output", options->outDir,
                    "Output directory (default: out/<path file's name>-compare)");
    cmd->add_flag("--no-render", options->noRender,
                  "Only the motion report, from the sampled poses (no POV-Ray)");
    cmd->add_flag("--no-mp4", options->noMp4, "Do not write compare.mp4");
    addCrfOption(*cmd, options->crf);
    cmd->add_option("--thumbnails", options->sheetOptions.maxThumbnails,
                    "Most thumbnails on the contact sheet")
        ->check(wholeNumberFrom(1))
        ->capture_default_str();
    cmd->add_option("-j,--jobs", render->jobs,
                    "povray processes rendering at once (default: 8 per core, as `render`)")
        ->check(wholeNumberFrom(0));
    cmd->add_option("--size", *size, "Image size WxH, overriding the path's");
    addChoiceOption(*cmd, "--quality", render->quality, renderQualityNames(),
                    "preview (no antialiasing) or final");
    cmd->add_flag("--force", render->force, "Render every frame, changed or not");
    addFramesOption(*cmd, options->frames,
                    "Frames to render and compose side by side (the motion report covers all)");
    addProgressOption(*cmd, *progress);
    addThreadsOption(*cmd, render->threadsPerProcess);
    addTimeoutOption(*cmd, render->frameTimeoutSeconds);
    addPovrayOption(*cmd, render->povray);
    addKeepGoingFlag(*cmd, render->keepGoing);
    addDofSamplesOption(*cmd, options->dofSamples);

    auto renderer = std::make_shared<std::optional<Renderer>>();
    auto blender = std::make_shared<BlenderRenderOptions>();
    addRendererOptions(*cmd, *renderer, *blender);

    auto clearance = std::make_shared<ClearanceCheckOptions>();
    addClearanceOptions(*cmd, *clearance,
                        "before rendering, report every run closer than D scene units (the "
                        "modes render all the same) and draw the curve on the map and the page");

    cmd->callback([&run, &verbosity, options, render, size, modes, progress, renderer, blender,
                   clearance, cmd] {
        options->modes = splitCommaSeparated(*modes);
        options->clearance = clearanceRequested(*cmd, *clearance, verbosity);
        run = [&verbosity, options, render, size, progress, renderer, blender]() -> int {
            if (options->clearance) {
                options->clearance->povray = render->povray;
                options->clearance->renderer = *renderer;  // as the modes render
                options->clearance->blender = blender->program;
            }
            options->quiet = verbosity == Verbosity::Quiet;
            if (!*progress && verbosity == Verbosity::Quiet)
                *progress = ProgressStyle::Quiet;
            if (!*progress && verbosity == Verbosity::Verbose)
                *progress = ProgressStyle::Lines;
            if (!size->empty()) {
                int width = 0, height = 0;
                parseImageSize(*size, width, height);
                render->width = width;
                render->height = height;
            }
            render->progress = progress->value_or(::isatty(STDOUT_FILENO) ? ProgressStyle::Bar
                                                                          : ProgressStyle::Lines);
            return imageModule().runCompare(*options, runnerRenderer(*render, *renderer, *blender),
                                            std::cout, std::cerr);
        };
    });
}

}  // namespace flypath::cli
