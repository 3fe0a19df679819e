#include "commands/render_command.h"

#include <unistd.h>

#include <ostream>

#include "path/path_file.h"
#include "path/sampling.h"
#include "render/frame_spec.h"

namespace flypath {

namespace fs = std::filesystem;

fs::path defaultOutDir(const fs::path& pathFile) {
    return fs::path("out") / pathFile.stem();
}

namespace {

// The one place where `flypath render` hands its frames to `flypath assemble`
// (issue 5): the image stage provides the function; until it lands this is a
// no-op. Runs only when every selected frame is in place, and before the
// summary line so that the summary stays last.
void assembleAfterRender(const RenderCommandOptions& options, const fs::path& outDir,
                         std::ostream& out, std::ostream& err) {
    (void)options;
    (void)outDir;
    (void)out;
    (void)err;
}

std::string frameList(const RenderReport& report) {
    std::string list;
    for (const FrameResult& r : report.frames) {
        if (r.outcome != FrameOutcome::Failed)
            continue;
        if (!list.empty())
            list += ",";
        list += std::to_string(r.frame);
    }
    return list;
}

}  // namespace

int runRender(const RenderCommandOptions& options, std::ostream& out, std::ostream& err) {
    std::vector<Diagnostic> warnings;
    const CameraPath path = loadPathFileOrThrow(options.pathFile, &warnings);
    for (const Diagnostic& d : warnings)
        err << formatDiagnostic(d) << '\n';

    RenderOptions render = options.render;
    if (!options.size.empty()) {
        int width = 0;
        int height = 0;
        parseImageSize(options.size, width, height);
        render.width = width;
        render.height = height;
    }
    const OrientationMode mode = options.orientation.value_or(path.orientation);
    const std::vector<Pose> poses = sampleTrack(path, mode);
    if (!options.frames.empty()) {
        render.frames = parseFrameSpec(options.frames, static_cast<int>(poses.size()));
    }
    render.progress = options.progress.value_or(::isatty(STDOUT_FILENO) ? ProgressStyle::Bar
                                                                        : ProgressStyle::Lines);
    const fs::path outDir =
        options.outDir.empty() ? defaultOutDir(options.pathFile) : options.outDir;

    const RenderReport report = renderPath(path, poses, outDir, render, out, err);
    if (report.interrupted) {
        err << "flypath: interrupted: finished frames are kept in " << (outDir / "frames").string()
            << "; run the same command again to resume\n";
    }
    if (report.failed > 0) {
        err << "flypath: " << report.failed << (report.failed == 1 ? " frame" : " frames")
            << " failed: " << frameList(report) << " (rerun with --frames " << frameList(report)
            << " after fixing)\n";
    }
    if (options.assemble && report.exitCode() == ExitCode::Ok) {
        assembleAfterRender(options, outDir, out, err);
    }
    err.flush();
    out << report.summaryLine() << '\n';
    out.flush();
    return static_cast<int>(report.exitCode());
}

}  // namespace flypath
