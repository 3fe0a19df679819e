#include "commands/render_command.h"

#include <unistd.h>

#include <algorithm>
#include <charconv>
#include <cstdlib>
#include <future>
#include <ostream>
#include <system_error>

#include "blender/blender_tool.h"
#include "core/atomic_file.h"
#include "core/error.h"
#include "core/messages.h"
#include "core/usable_cpus.h"
#include "image_commands/assemble_command.h"
#include "image_module/image_module.h"
#include "path/path_file.h"
#include "path/sampling.h"
#include "render/content_hash.h"
#include "render/frame_spec.h"
#include "render/output_folder.h"
#include "render/output_layout.h"
#include "render/povray/povray.h"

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
        say(err) << "assemble: " << e.what() << " (the frames are kept)\n";
        return e.code();
    }
}

// The page carries every frame of the path (names, motion samples): 21.5 MB of
// data and 2.2 s to open at 50,000 frames (docs/benchmarks.md), and for a million
// frames 243 MB and half a minute to write, whatever --frames selects.
bool pathFitsReportPage(const PreparedFrames& prepared) {
    return frameCount(prepared.path) <= kReportPageMaxFrames;
}

// The report page (image_commands/report_pages.h), also when frames failed: it shows the
// frames there are; said on `out` unless the run is quiet. A page that cannot be
// written turns into the exit code.
ExitCode reportAfterRender(const PreparedFrames& prepared, const ClearanceCurve* clearance,
                           bool quiet, std::ostream& out, std::ostream& err) {
    if (!pathFitsReportPage(prepared)) {
        if (!quiet) {
            note(err) << "no report page: the path has " << frameCount(prepared.path)
                      << " frames, the page shows at most " << kReportPageMaxFrames << '\n';
        }
        return ExitCode::Ok;
    }
    try {
        const fs::path page = imageModule().writeRenderPage(
            prepared.path, prepared.path.orientation,
            OutputLayout(prepared.outDir, prepared.render.naming.value_or(FrameNaming{})),
            clearance);
        if (!quiet)
            out << "wrote the report page " << page.string() << '\n';
        return ExitCode::Ok;
    } catch (const Error& e) {
        say(err) << "report page: " << e.what() << " (the frames are kept)\n";
        return e.code();
    }
}

/// The frames of `report` with `outcome`, sorted.
std::vector<int> framesWith(const RenderReport& report, FrameOutcome outcome) {
    std::vector<int> frames;
    for (const FrameResult& r : report.frames) {
        if (r.outcome == outcome)
            frames.push_back(r.frame);
    }
    std::sort(frames.begin(), frames.end());
    return frames;
}

}  // namespace

RenderRecord renderRecord(const PreparedFrames& prepared, const RenderCommandOptions& options) {
    RenderRecord record;
    // Links resolved: two spellings of one file are one path.
    std::error_code ec;
    const fs::path canonical = fs::weakly_canonical(options.pathFile, ec);
    record.pathFile = (ec ? fs::absolute(options.pathFile).lexically_normal() : canonical).string();
    ContentHash pathHash;
    pathHash.addBytes(readWholeFile(options.pathFile));
    record.pathHash = pathHash.hex();
    record.orientation =
        orientationModeNames().nameOf(options.orientation.value_or(prepared.path.orientation));
    record.fps = prepared.path.fps;
    record.startTime = prepared.path.keys.front().time;
    // The path's size unless --size (renderSetup's rule, which also needs a .pov scene).
    record.width = prepared.render.width.value_or(prepared.path.width);
    record.height = prepared.render.height.value_or(prepared.path.height);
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
    if (render.dofSamples)
        path.lens.samples = *render.dofSamples;
    std::vector<Pose> poses = sampleTrack(path, orientation.value_or(path.orientation));
    if (!frames.empty()) {
        std::string cut;
        render.frames = parseFrameSpec(frames, static_cast<int>(poses.size()), &cut);
        if (!cut.empty())
            note(err) << cut << '\n';
    }
    render.naming = FrameNaming::forFrames(static_cast<int>(poses.size()),
                                           render.naming ? render.naming->startNumber : 0);
    return {std::move(path), std::move(poses), std::move(render),
            outDir.empty() ? defaultOutDir(pathFile) : outDir};
}

std::optional<int> chunkIndexFor(const std::optional<int>& chunkSize,
                                 const std::optional<int>& chunkIndex,
                                 const char* slurmArrayTaskId) {
    if (!chunkSize) {
        if (chunkIndex)
            throw Error(ExitCode::BadInput, "--chunk-index needs --chunk-size");
        return std::nullopt;
    }
    if (chunkIndex)
        return chunkIndex;
    if (!slurmArrayTaskId) {
        throw Error(ExitCode::BadInput,
                    "--chunk-size needs --chunk-index (or SLURM_ARRAY_TASK_ID, as a Slurm array "
                    "task has)");
    }
    const std::string text = slurmArrayTaskId;
    int index = -1;
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), index);
    if (text.empty() || ec != std::errc() || end != text.data() + text.size() || index < 0) {
        throw Error(ExitCode::BadInput, "SLURM_ARRAY_TASK_ID='" + text.substr(0, 40) +
                                            "' is not a chunk index (a whole number >= 0)");
    }
    return index;
}

namespace {

/// Narrows the selection to the chunk `--chunk-size`/`--chunk-index` name.
/// False (after saying so on `err`) when the chunk is past the end.
bool selectChunk(const RenderCommandOptions& options, PreparedFrames& prepared, std::ostream& err) {
    const std::optional<int> index =
        chunkIndexFor(options.chunkSize, options.chunkIndex, std::getenv("SLURM_ARRAY_TASK_ID"));
    if (!index)
        return true;
    std::vector<int>& frames = prepared.render.frames;
    if (frames.empty())
        frames = allFrames(static_cast<int>(prepared.poses.size()));
    const int size = *options.chunkSize;
    const int chunks = chunkCount(frames.size(), size);
    std::vector<int> chunk = frameChunk(frames, size, *index);
    if (chunk.empty()) {
        say(err) << "chunk " << *index << " is past the end: the selection's " << frames.size()
                 << (frames.size() == 1 ? " frame make " : " frames make ") << chunks
                 << (chunks == 1 ? " chunk" : " chunks") << " of " << size
                 << (chunks > 0 ? " (0-" + std::to_string(chunks - 1) + ")" : std::string())
                 << "; nothing to render\n";
        return false;
    }
    say(err) << "chunk " << *index << " of chunks 0-" << chunks - 1 << ": frames " << chunk.front()
             << " to " << chunk.back() << " (" << chunk.size()
             << (chunk.size() == 1 ? " frame)\n" : " frames)\n");
    frames = std::move(chunk);
    return true;
}

}  // namespace

int runRender(const RenderCommandOptions& options, std::ostream& out, std::ostream& err) {
    if (options.clearance && options.chunkSize) {
        throw Error(ExitCode::BadInput,
                    "--clearance measures the whole path: run it once (flypath check "
                    "--clearance), not in every --chunk-size task");
    }
    RenderOptions render = options.render;
    render.progress = options.progress.value_or(::isatty(STDOUT_FILENO) ? ProgressStyle::Bar
                                                                        : ProgressStyle::Lines);
    PreparedFrames prepared = prepareFrames(options.pathFile, options.outDir, options.orientation,
                                            options.frames, options.size, render, err);
    const fs::path& outDir = prepared.outDir;
    // The report page and the assembly load the image module (0.35 CPU-s):
    // on a thread of its own once the render's cores fall idle, in the
    // shadow of the last frames and povray's shut-down, rather than after
    // them. (The thread only loads libraries; children are started from
    // this one, whose end their parent-death signal is tied to. The
    // future's destructor waits for the load on every way out.)
    std::future<void> imageModuleLoad;
    const bool writesPage = options.report && pathFitsReportPage(prepared);
    if ((writesPage || options.assemble) && !options.chunkSize) {
        prepared.render.whenCoresFallIdle = [&imageModuleLoad] {
            // A load that fails is tried again, and reported, where it is used.
            imageModuleLoad = std::async(std::launch::async, [] { imageModule(); });
        };
    }
    if (!selectChunk(options, prepared, err)) {
        out << RenderReport().summaryLine() << '\n';
        return static_cast<int>(ExitCode::Ok);
    }
    const Renderer renderer = chooseRenderer(prepared.path, options.renderer);
    // A missing renderer (exit 4) claims no folder. (Only looked up: the
    // runner asks povray for its version, which takes 0.2 s.)
    if (renderer == Renderer::Povray)
        requirePovray(prepared.render.povray);
    else
        blender::findBlender(options.blender.program);
    // The folder's record lives in manifest.json, written under the folder's
    // lock; a lock-free run (NFS without working locks, docs/farms.md)
    // writes only its own fragment, so it neither checks nor records it.
    if (!prepared.render.lockFreeManifest) {
        prepared.render.claimedManifest =
            claimOutputFolder(outDir, renderRecord(prepared, options), prepared.render.force, err)
                .manifest;
    }
    std::optional<ClearanceCurve> clearance;
    if (options.clearance) {
        ClearanceCheckOptions measure = *options.clearance;
        measure.povray = prepared.render.povray;
        measure.renderer = renderer;  // measured by the renderer that renders the frames
        measure.blender = options.blender.program;
        clearance = clearanceBeforeRender(prepared.path, measure, OutputLayout(outDir).reportDir(),
                                          out, err);
        out.flush();
    }

    const RenderReport report = renderPath({renderer, options.blender}, prepared.path,
                                           prepared.poses, outDir, prepared.render, out, err);
    if (report.interrupted) {
        say(err) << "interrupted: finished frames are kept in "
                 << OutputLayout(outDir).framesDir().string()
                 << "; run the same command again to resume\n";
    }
    if (report.failed > 0) {
        const std::vector<int> failed = framesWith(report, FrameOutcome::Failed);
        say(err) << report.failed << (report.failed == 1 ? " frame" : " frames")
                 << " failed: " << describeFrameRanges(frameRanges(failed), 20)
                 << " (rerun with --frames " << formatFrameSpec(failed) << " after fixing)\n";
        const std::vector<FrameRange> notRun =
            frameRanges(framesWith(report, FrameOutcome::NotRun));
        if (!notRun.empty() && !report.interrupted) {
            say(err) << countFrames(notRun) << " not rendered: " << describeFrameRanges(notRun, 20)
                     << '\n';
        }
    }
    ExitCode code = report.exitCode();
    if (options.assemble && !options.chunkSize && code == ExitCode::Ok) {
        code = assembleAfterRender(outDir, options, out, err);
    }
    if (options.report && !options.chunkSize && !report.interrupted) {
        const ExitCode page = reportAfterRender(prepared, clearance ? &*clearance : nullptr,
                                                options.progress == ProgressStyle::Quiet, out, err);
        code = code == ExitCode::Ok ? page : code;
    }
    err.flush();
    out << report.summaryLine() << '\n';
    out.flush();
    return static_cast<int>(code);
}

}  // namespace flypath
