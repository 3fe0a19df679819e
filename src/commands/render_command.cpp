#include "commands/render_command.h"

#include <unistd.h>

#include <ostream>

#include "commands/assemble_command.h"
#include "commands/image_module.h"
#include "path/path_file.h"
#include "path/sampling.h"
#include "render/frame_spec.h"
#include "render/output_layout.h"

namespace flypath {

namespace fs = std::filesystem;

fs::path defaultOutDir(const fs::path& pathFile) {
    return fs::path("out") / pathFile.stem();
}

namespace {

// The one place where `flypath render` hands its frames to `flypath assemble`. Runs only
// when every selected frame is in place, and before the summary line so that the summary
// stays last. A failed assembly keeps the frames and turns into the exit code.
ExitCode assembleAfterRender(const CameraPath& path, const fs::path& outDir, std::ostream& out,
                             std::ostream& err) {
    AssembleOptions assemble;
    assemble.outDir = outDir;
    assemble.fps = path.fps;
    assemble.startTime = path.keys.front().time;
    try {
        return imageModule().assembleOutputs(assemble, out, err).code;
    } catch (const Error& e) {
        err << "flypath: assemble: " << e.what() << " (the frames are kept)\n";
        return e.code();
    }
}

// The report page (commands/report_pages.h), also when frames failed: it shows the
// frames there are. A page that cannot be written turns into the exit code.
ExitCode reportAfterRender(const PreparedFrames& prepared, std::ostream& out, std::ostream& err) {
    try {
        const fs::path page = imageModule().writeRenderPage(
            prepared.path, prepared.path.orientation, prepared.outDir);
        out << "wrote the report page " << page.string() << '\n';
        return ExitCode::Ok;
    } catch (const Error& e) {
        err << "flypath: report page: " << e.what() << " (the frames are kept)\n";
        return e.code();
    }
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
    return {std::move(path), std::move(poses), std::move(render),
            outDir.empty() ? defaultOutDir(pathFile) : outDir};
}

int runRender(const RenderCommandOptions& options, std::ostream& out, std::ostream& err) {
    RenderOptions render = options.render;
    if (!render.frameCheck)
        render.frameCheck = imageModuleFrameCheck();
    render.progress = options.progress.value_or(::isatty(STDOUT_FILENO) ? ProgressStyle::Bar
                                                                        : ProgressStyle::Lines);
    const PreparedFrames prepared =
        prepareFrames(options.pathFile, options.outDir, options.orientation, options.frames,
                      options.size, render, err);
    const fs::path& outDir = prepared.outDir;

    const RenderReport report =
        renderPath(prepared.path, prepared.poses, outDir, prepared.render, out, err);
    if (report.interrupted) {
        err << "flypath: interrupted: finished frames are kept in "
            << OutputLayout(outDir).framesDir().string()
            << "; run the same command again to resume\n";
    }
    if (report.failed > 0) {
        err << "flypath: " << report.failed << (report.failed == 1 ? " frame" : " frames")
            << " failed: " << frameList(report) << " (rerun with --frames " << frameList(report)
            << " after fixing)\n";
    }
    ExitCode code = report.exitCode();
    if (options.assemble && code == ExitCode::Ok) {
        code = assembleAfterRender(prepared.path, outDir, out, err);
    }
    if (options.report && !report.interrupted) {
        const ExitCode page = reportAfterRender(prepared, out, err);
        code = code == ExitCode::Ok ? page : code;
    }
    err.flush();
    out << report.summaryLine() << '\n';
    out.flush();
    return static_cast<int>(code);
}

}  // namespace flypath
