#include "image_commands/compare_command.h"

#include <set>
#include <string>

#include "commands/clearance_check.h"
#include "core/error.h"
#include "core/messages.h"
#include "image/comparison_sequence.h"
#include "image/frame_sequence.h"
#include "image_commands/report_pages.h"
#include "path/path_file.h"
#include "path/pose_match.h"
#include "path/sampling.h"
#include "path/suggest.h"
#include "render/frame_spec.h"
#include "render/output_folder.h"
#include "render/output_layout.h"
#include "report/motion_report.h"
#include "report/path_map.h"
#include "report/path_motion.h"

namespace flypath {

namespace fs = std::filesystem;

std::vector<OrientationMode> parseCompareModes(const std::vector<std::string>& names) {
    std::vector<OrientationMode> modes;
    std::set<std::string> seen;
    for (const std::string& name : names) {
        const std::optional<OrientationMode> mode = orientationModeNames().parse(name);
        if (!mode) {
            throw Error(ExitCode::BadInput, "--modes: unknown mode '" + name + "' (expected " +
                                                joinNames(orientationModeNames().names()) + ")");
        }
        if (!seen.insert(name).second) {
            throw Error(ExitCode::BadInput, "--modes: '" + name + "' is given twice");
        }
        modes.push_back(*mode);
    }
    if (modes.size() < 2) {
        throw Error(ExitCode::BadInput, "--modes needs at least two modes, e.g. squad,euler");
    }
    return modes;
}

fs::path compareOutDir(const CompareOptions& options) {
    if (!options.outDir.empty())
        return options.outDir;
    return fs::path("out") / (options.pathFile.stem().string() + "-compare");
}

namespace {

/// What every step of a comparison reads: the path, its motion report, the
/// frames to render and where everything goes.
struct Comparison {
    explicit Comparison(const CompareOptions& given) : options(given) {}

    const CompareOptions& options;
    CameraPath path;
    std::vector<OrientationMode> modes;
    MotionReport report;
    /// The frames rendered and composed side by side (`--frames`, else all).
    std::vector<int> selected;
    fs::path outDir;
    FrameNaming naming;
};

/// Renders each mode through `render`, in order, each taking the frames it
/// shares with an earlier mode from that mode's folder. Returns Ok with
/// `compared` filled in, Interrupted, or FramesFailed (said on `err`) at the
/// first mode that failed.
ExitCode renderModes(const Comparison& run, const ModeRenderer& render, std::ostream& info,
                     std::ostream& err, std::vector<ComparedMode>& compared) {
    std::vector<fs::path> earlier;
    std::vector<std::vector<Pose>> earlierPoses;
    for (OrientationMode mode : run.modes) {
        const std::string name(toString(mode));
        std::vector<Pose> poses = sampleTrack(run.path, mode);
        // A camera an earlier mode has at the same frame (within a tolerance far
        // below a pixel) is given that mode's pose exactly: the same scene text,
        // so the runner links the earlier frame instead of rendering it again.
        shareSamePoses(poses, earlierPoses);
        ModeRenderRequest request;
        request.path = &run.path;
        request.mode = mode;
        request.poses = &poses;
        request.outDir = run.outDir / name;
        request.reuseFrom = earlier;
        if (!run.options.frames.empty())
            request.frames = run.selected;
        request.naming = run.naming;
        info << "== " << name << " -> " << request.outDir.string() << '\n';
        const ModeRenderOutcome outcome = render(request, info, err);
        info << name << ": rendered " << outcome.rendered << ", reused from an earlier mode "
             << outcome.reused << ", unchanged " << (outcome.skipped - outcome.reused)
             << ", failed " << outcome.failed << '\n';
        if (outcome.interrupted)
            return ExitCode::Interrupted;
        if (outcome.failed > 0) {
            sayError(err) << outcome.failed << " frame(s) of " << name
                          << " failed; the report is written, the side-by-side sequence is not\n";
            return ExitCode::FramesFailed;
        }
        std::vector<double> deviation;
        const std::vector<double>& all = run.report.modes[compared.size()].deviation;
        for (int frame : run.selected)
            deviation.push_back(all[static_cast<std::size_t>(frame)]);
        compared.push_back(
            {name, OutputLayout(request.outDir, run.naming).framesDir(), std::move(deviation)});
        earlier.push_back(request.outDir);
        earlierPoses.push_back(std::move(poses));
    }
    return ExitCode::Ok;
}

/// The rendered modes side by side: the frames, heat maps, GIF, MP4, contact
/// sheet and image_difference.csv, each file said on `info`. Returns ffmpeg's
/// error when the MP4 failed, else "".
std::string writeSideBySide(const Comparison& run, const std::vector<ComparedMode>& compared,
                            std::ostream& info, std::ostream& err) {
    const CompareOptions& options = run.options;
    const fs::path& outDir = run.outDir;
    std::vector<double> selectedTimes;
    for (int frame : run.selected)
        selectedTimes.push_back(run.report.times[static_cast<std::size_t>(frame)]);
    SequenceOutputs outputs;
    // A stride selection (0-96x4) plays at fps / 4, as assemble plays a render's.
    outputs.fps = run.path.fps / selectionStep(run.selected);
    outputs.labelFps = run.path.fps;
    outputs.startTime = run.report.times.front();
    outputs.gif = outDir / CompareFiles::gif;
    outputs.sheet = outDir / CompareFiles::sheet;
    if (!options.noMp4)
        outputs.mp4 = outDir / CompareFiles::mp4;
    outputs.crf = options.crf;
    outputs.sheetOptions = options.sheetOptions;
    const ComparisonResult result = writeComparisonSequence(
        compared, run.selected, selectedTimes, outDir / CompareFiles::sideBySideDir, run.naming,
        outputs, err, outDir / CompareFiles::heatmapsDir);
    writeDifferenceCsv(result, compared.front().name,
                       outDir / CompareFiles::reportDir / CompareFiles::imageDifferenceCsv);

    info << "wrote " << run.selected.size() << " side-by-side frames to "
         << (outDir / CompareFiles::sideBySideDir).string() << '\n';
    if (result.sequence.gif)
        info << "wrote " << outputs.gif->string() << '\n';
    if (result.sequence.mp4Written)
        info << "wrote " << outputs.mp4->string() << '\n';
    if (result.sequence.sheetWritten)
        info << "wrote " << outputs.sheet->string() << '\n';
    return result.sequence.mp4Error;
}

}  // namespace

int runCompare(const CompareOptions& options, const ModeRenderer& render, std::ostream& out,
               std::ostream& err) {
    Comparison run(options);
    run.modes = parseCompareModes(options.modes);
    // --quiet: what is not the summary table goes nowhere (a stream without a buffer).
    std::ostream discarded(nullptr);
    std::ostream& info = options.quiet ? discarded : out;
    std::vector<Diagnostic> warnings;
    run.path = loadPathFileOrThrow(options.pathFile, &warnings);
    printDiagnostics(err, warnings);
    if (options.dofSamples)
        run.path.lens.samples = *options.dofSamples;
    run.outDir = compareOutDir(options);
    const fs::path reportDir = run.outDir / CompareFiles::reportDir;

    // The report needs only the sampled poses: it comes first and stands even
    // when rendering fails.
    run.report = measurePathMotion(run.path, run.modes);
    const int frameCount = static_cast<int>(run.report.frames.size());
    // A bad --frames is bad input before anything is written.
    run.selected =
        options.frames.empty() ? run.report.frames : parseFrameSpec(options.frames, frameCount);
    run.naming = compareFrameNaming(frameCount);
    // Measured once bad input is ruled out: the probes take seconds.
    std::optional<ClearanceCurve> clearance;
    if (options.clearance)
        clearance = clearanceBeforeRender(run.path, *options.clearance, reportDir, info, err);
    const ClearanceCurve* curve = clearance ? &*clearance : nullptr;
    const std::vector<ModeSummary> summary = writeMotionReport(run.report, reportDir);
    writePathMap(run.path, run.modes, reportDir / ReportFiles::pathMap, curve);
    info << "wrote the motion report to " << reportDir.string() << '\n';
    // The report page, then the summary table last.
    const auto finish = [&](bool rendered) {
        info
            << "wrote the report page "
            << writeComparePage(run.path, run.report, summary, run.outDir, rendered, curve).string()
            << '\n';
        out << '\n' << formatSummaryTable(summary);
    };
    if (options.noRender) {
        finish(false);
        return static_cast<int>(ExitCode::Ok);
    }

    std::vector<ComparedMode> compared;
    const ExitCode rendered = renderModes(run, render, info, err, compared);
    if (rendered == ExitCode::FramesFailed)
        finish(false);
    if (rendered != ExitCode::Ok)
        return static_cast<int>(rendered);
    const std::string mp4Error = writeSideBySide(run, compared, info, err);
    finish(true);
    if (!mp4Error.empty()) {
        sayError(err) << mp4Error << '\n';
        return static_cast<int>(ExitCode::IoError);
    }
    return static_cast<int>(ExitCode::Ok);
}

}  // namespace flypath
