#include <iostream>
#include <memory>

#include "cli/cli.h"
#include "image_commands/assemble_command.h"
#include "image_module/image_module.h"

namespace flypath::cli {

void addAssembleCommand(CLI::App& app, CommandRunner& run, const Verbosity& verbosity) {
    CLI::App* cmd = app.add_subcommand(
        "assemble",
        "Assemble a render's frames (OUTDIR/frames/frame_NNNN.png) into an animated GIF, an MP4\n"
        "(with ffmpeg) and a contact sheet.\n"
        "The frames, their rate and start time come from OUTDIR/manifest.json when a render "
        "wrote it.\n"
        "Example: flypath assemble out/flythrough --fps 24");
    auto options = std::make_shared<AssembleOptions>();
    auto gif = std::make_shared<std::string>();
    auto mp4 = std::make_shared<std::string>();
    auto sheet = std::make_shared<std::string>();
    cmd->add_option("OUTDIR", options->outDir, "The render's output directory")->required();
    cmd->add_option("--gif", *gif, "Animated GIF to write (default: OUTDIR/animation.gif)");
    cmd->add_option("--mp4", *mp4,
                    "MP4 to write (default: OUTDIR/animation.mp4); needs ffmpeg, and naming it "
                    "makes a missing ffmpeg an error (exit 4)");
    cmd->add_option("--sheet", *sheet,
                    "Contact sheet to write (default: OUTDIR/contact_sheet.png)");
    cmd->add_option("--fps", options->fps,
                    "Frames per second the GIF and MP4 play at (default: the path's, from the "
                    "manifest, divided by the selection's step: 0-96x4 plays at fps/4; 24 "
                    "without a manifest)")
        ->check(positiveFiniteNumber());
    cmd->add_option("--start-time", options->startTime,
                    "Time of frame 0 in seconds, for the contact sheet's labels (default: the "
                    "manifest's, else 0)");
    addCrfOption(*cmd, options->crf);
    addChoiceOption(*cmd, "--progress", options->progress, progressNames(),
                    "Progress on stderr: auto (a bar on a terminal, else a line per step), bar, "
                    "lines or none");
    cmd->add_option("--thumbnails", options->sheetOptions.maxThumbnails,
                    "Most thumbnails on the contact sheet (frames are sampled evenly)")
        ->check(wholeNumberFrom(1))
        ->capture_default_str();
    cmd->add_option("--thumbnail-width", options->sheetOptions.thumbnailWidth,
                    "Thumbnail width in pixels")
        ->check(wholeNumberFrom(1))
        ->capture_default_str();
    cmd->add_flag("--no-gif", options->noGif, "Do not write the GIF");
    cmd->add_flag("--no-mp4", options->noMp4, "Do not write the MP4");
    cmd->add_flag("--no-sheet", options->noSheet, "Do not write the contact sheet");

    cmd->callback([&run, &verbosity, options, gif, mp4, sheet] {
        run = [&verbosity, options, gif, mp4, sheet]() -> int {
            if (!gif->empty())
                options->gif = *gif;
            if (!mp4->empty())
                options->mp4 = *mp4;
            if (!sheet->empty())
                options->sheet = *sheet;
            // --progress, when given, wins over --quiet and --verbose (as render's).
            if (!options->progress && verbosity == Verbosity::Quiet)
                options->progress = ProgressStyle::Quiet;
            if (!options->progress && verbosity == Verbosity::Verbose)
                options->progress = ProgressStyle::Lines;
            std::ostream discarded(nullptr);  // no buffer: writes nothing
            std::ostream& out = verbosity == Verbosity::Quiet ? discarded : std::cout;
            return imageModule().runAssemble(*options, out, std::cerr);
        };
    });
}

}  // namespace flypath::cli
