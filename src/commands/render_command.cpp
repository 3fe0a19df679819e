#include "commands/render_command.h"

#include <unistd.h>

#include <algorithm>
#include <ostream>
#include <system_error>

#include "commands/assemble_command.h"
#include "commands/image_module.h"
#include "path/path_file.h"
#include "path/sampling.h"
#include "render/frame_spec.h"
#include "render/output_folder.h"
#include "render/output_layout.h"
#include "render/povray.h"

namespace flypath {

namespace fs = std::filesystem;

fs::path defaultOutDir(const fs::path& pathFile) {
    return fs::path("out") / pathFile.stem();
}

namespace {

// The one place where `flypath render` hands its frames to `flypath assemble`. Runs only
// when every selected frame is in place, and before the summary line so that the summary
// stays last. A failed assembly keeps the frames and turns into the exit code. Assemble
// takes the frames, their rate and start time from the manifest's record.
ExitCode assembleAfterRender(const fs::path& outDir, const RenderCommandOptions& options,
                             std::ostream& out, std::ostream& err) {
    AssembleOptions assemble;
    assemble.outDir = outDir;
    // A bar on a terminal as the render's; lines or nothing as the render's.
    assemble.progress = options.progress;
    assemble.crf = options.crf;
    try {
        return imageModule().assembleOutputs(assemble, out, err).code;
    } catch (const Error& e) {
        err << "flypath: assemble: " << e.what() << " (the frames are kept)\n";
        return e.code();
    }
}

// The report page (commands/report_pages.h), also when frames failed: it shows the
// frames there are; said on `out` unless the run is quiet. A page that cannot be
// written turns into the exit code.
ExitCode reportAfterRender(const PreparedFrames& prepared, bool quiet, std::ostream& out,
                           std::ostream& err) {
    try {
        const fs::path page = imageModule().writeRenderPage(
            prepared.path, prepared.path.orientation,
            OutputLayout(prepared.outDir, prepared.render.naming.value_or(FrameNaming{})));
        if (!quiet)
            out << "wrote the report page " << page.string() << '\n';
        return ExitCode::Ok;
    } catch (const Error& e) {
        err << "flypath: report page: " << e.what() << " (the frames are kept)\n";
        return e.code();
    }
}

/// The frames of `report` with `outcome`, as ranges.
std::vector<FrameRange> framesWith(const RenderReport& report, FrameOutcome outcome) {
    std::vector<int> frames;
    for (const FrameResult& r : report.frames) {
        if (r.outcome == outcome)
            frames.push_back(r.frame);
    }
    std::sort(frames.begin(), frames.end());
    return frameRanges(frames);
}

}  // namespace

RenderRecord renderRecord(const PreparedFrames& prepared, const RenderCommandOptions& options) {
    const RenderSetup setup = renderSetup(prepared.path, prepared.render);
    RenderRecord record;
    // Links resolved: two spellings of one file are one path.
    std::error_code ec;
    const fs::path canonical = fs::weakly_canonical(options.pathFile, ec);
    record.pathFile = (ec ? fs::absolute(options.pathFile).lexically_normal() : canonical).string();
    record.orientation =
        orientationModeNames().nameOf(options.orientation.value_or(prepared.path.orientation));
    record.fps = prepared.path.fps;
    record.startTime = prepared.path.keys.front().time;
    record.width = setup.width;
    record.height = setup.height;
    record.quality = renderQualityNames().nameOf(prepared.render.quality);
    record.frameCount = static_cast<int>(prepared.poses.size());
    record.selection = formatFrameSpec(prepared.render.frames.empty() ? allFrames(record.frameCount)
                                                                      : prepared.render.frames);
    const FrameNaming naming = prepared.render.naming.value_or(FrameNaming{});
    record.digits = naming.digits;
    record.startNumber = naming.startNumber;
    return record;
}

PreparedFrames prepareFrames(const fs::path& pathFile, const fs::path& outDir,
                             const std::optional<OrientationMode>& orientation,
                             const std::string& frames, const std::string& size,
                             RenderOptions render, std::ostream& err) {
    std::vector<Diagnostic> warnings;
    CameraPath path = loadPathFileForMode(pathFile, orientation, &warnings);
    printDiagnostics(err, warnings);

    if (!size.empty()) {
        int width = 0;
        int height = 0;
        parseImageSize(size, width, height);
        render.width = width;
        render.height = height;
    }
    std::vector<Pose> poses = sampleTrack(path, orientation.value_or(path.orientation));
    if (!frames.empty())
        render.frames = parseFrameSpec(frames, static_cast<int>(poses.size()));
    render.naming = FrameNaming::forFrames(static_cast<int>(poses.size()),
                                           render.naming ? render.naming->startNumber : 0);
    return {std::move(path), std::move(poses), std::move(render),
            outDir.empty() ? defaultOutDir(pathFile) : outDir};
}

int runRender(const RenderCommandOptions& options, std::ostream& out, std::ostream& err) {
    RenderOptions render = options.render;
    render.progress = options.progress.value_or(::isatty(STDOUT_FILENO) ? ProgressStyle::Bar
                                                                        : ProgressStyle::Lines);
    const PreparedFrames prepared =
        prepareFrames(options.pathFile, options.outDir, options.orientation, options.frames,
                      options.size, render, err);
    const fs::path& outDir = prepared.outDir;
    // A missing povray (exit 4) claims no folder.
    findPovray(prepared.render.povray);
    claimOutputFolder(outDir, renderRecord(prepared, options), prepared.render.force, err);

    const RenderReport report =
        renderPath(prepared.path, prepared.poses, outDir, prepared.render, out, err);
    if (report.interrupted) {
        err << "flypath: interrupted: finished frames are kept in "
            << OutputLayout(outDir).framesDir().string()
            << "; run the same command again to resume\n";
    }
    if (report.failed > 0) {
        const std::vector<FrameRange> failed = framesWith(report, FrameOutcome::Failed);
        err << "flypath: " << report.failed << (report.failed == 1 ? " frame" : " frames")
            << " failed: " << describeFrameRanges(failed, 20) << " (rerun with --frames "
            << frameSpecText(failed) << " after fixing)\n";
        const std::vector<FrameRange> notRun = framesWith(report, FrameOutcome::NotRun);
        if (!notRun.empty() && !report.interrupted) {
            err << "flypath: " << countFrames(notRun)
                << " not rendered: " << describeFrameRanges(notRun, 20) << '\n';
        }
    }
    ExitCode code = report.exitCode();
    if (options.assemble && code == ExitCode::Ok) {
        code = assembleAfterRender(outDir, options, out, err);
    }
    if (options.report && !report.interrupted) {
        const ExitCode page =
            reportAfterRender(prepared, options.progress == ProgressStyle::Quiet, out, err);
        code = code == ExitCode::Ok ? page : code;
    }
    err.flush();
    out << report.summaryLine() << '\n';
    out.flush();
    return static_cast<int>(code);
}

}  // namespace flypath
