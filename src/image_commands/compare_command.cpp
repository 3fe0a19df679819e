#include "image_commands/compare_command.h"

#include <set>
#include <string>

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

int runCompare(const CompareOptions& options, const ModeRenderer& render, std::ostream& out,
               std::ostream& err) {
    const std::vector<OrientationMode> modes = parseCompareModes(options.modes);
    // --quiet: what is not the summary table goes nowhere (a stream without a buffer).
    std::ostream discarded(nullptr);
    std::ostream& info = options.quiet ? discarded : out;
    std::vector<Diagnostic> warnings;
    const CameraPath path = loadPathFileOrThrow(options.pathFile, &warnings);
    printDiagnostics(err, warnings);
    const fs::path outDir = compareOutDir(options);
    const fs::path reportDir = outDir / CompareFiles::reportDir;

    // The report needs only the sampled poses: it comes first and stands even
    // when rendering fails.
    const MotionReport report = measurePathMotion(path, modes);
    // A bad --frames is bad input before anything is written.
    const std::vector<int> selected =
        options.frames.empty()
            ? report.frames
            : parseFrameSpec(options.frames, static_cast<int>(report.frames.size()));
    const std::vector<ModeSummary> summary = writeMotionReport(report, reportDir);
    writePathMap(path, modes, reportDir / ReportFiles::pathMap);
    info << "wrote the motion report to " << reportDir.string() << '\n';
    const std::string table = formatSummaryTable(summary);
    const auto writePage = [&](bool rendered) {
        info << "wrote the report page "
             << writeComparePage(path, report, summary, outDir, rendered).string() << '\n';
    };
    if (options.noRender) {
        writePage(false);
        out << '\n' << table;
        return static_cast<int>(ExitCode::Ok);
    }

    const FrameNaming naming = compareFrameNaming(static_cast<int>(report.frames.size()));
    std::vector<ComparedMode> compared;
    std::vector<fs::path> earlier;
    std::vector<std::vector<Pose>> earlierPoses;
    for (OrientationMode mode : modes) {
        const std::string name(toString(mode));
        std::vector<Pose> poses = sampleTrack(path, mode);
        // A camera an earlier mode has at the same frame (within a tolerance far
        // below a pixel) is given that mode's pose exactly: the same scene text,
        // so the runner links the earlier frame instead of rendering it again.
        shareSamePoses(poses, earlierPoses);
        ModeRenderRequest request;
        request.path = &path;
        request.mode = mode;
        request.poses = &poses;
        request.outDir = outDir / name;
        request.reuseFrom = earlier;
        if (!options.frames.empty())
            request.frames = selected;
        request.naming = naming;
        info << "== " << name << " -> " << request.outDir.string() << '\n';
        const ModeRenderOutcome outcome = render(request, info, err);
        info << name << ": rendered " << outcome.rendered << ", reused from an earlier mode "
             << outcome.reused << ", unchanged " << (outcome.skipped - outcome.reused)
             << ", failed " << outcome.failed << '\n';
        if (outcome.interrupted)
            return static_cast<int>(ExitCode::Interrupted);
        if (outcome.failed > 0) {
            sayError(err) << outcome.failed << " frame(s) of " << name
                          << " failed; the report is written, the side-by-side sequence is not\n";
            writePage(false);
            out << '\n' << table;
            return static_cast<int>(ExitCode::FramesFailed);
        }
        std::vector<double> deviation;
        const std::vector<double>& all = report.modes[compared.size()].deviation;
        for (int frame : selected)
            deviation.push_back(all[static_cast<std::size_t>(frame)]);
        compared.push_back(
            {name, OutputLayout(request.outDir, naming).framesDir(), std::move(deviation)});
        earlier.push_back(request.outDir);
        earlierPoses.push_back(std::move(poses));
    }

    std::vector<double> selectedTimes;
    for (int frame : selected)
        selectedTimes.push_back(report.times[static_cast<std::size_t>(frame)]);
    SequenceOutputs outputs;
    // A stride selection (0-96x4) plays at fps / 4, as assemble plays a render's.
    outputs.fps = path.fps / selectionStep(selected);
    outputs.labelFps = path.fps;
    outputs.startTime = report.times.front();
    outputs.gif = outDir / CompareFiles::gif;
    outputs.sheet = outDir / CompareFiles::sheet;
    if (!options.noMp4)
        outputs.mp4 = outDir / CompareFiles::mp4;
    outputs.crf = options.crf;
    outputs.sheetOptions = options.sheetOptions;
    const ComparisonResult result = writeComparisonSequence(
        compared, selected, selectedTimes, outDir / CompareFiles::sideBySideDir, naming, outputs,
        err, outDir / CompareFiles::heatmapsDir);
    writeDifferenceCsv(result, compared.front().name, reportDir / CompareFiles::imageDifferenceCsv);

    info << "wrote " << selected.size() << " side-by-side frames to "
         << (outDir / CompareFiles::sideBySideDir).string() << '\n';
    if (result.sequence.gif)
        info << "wrote " << outputs.gif->string() << '\n';
    if (result.sequence.mp4Written)
        info << "wrote " << outputs.mp4->string() << '\n';
    if (result.sequence.sheetWritten)
        info << "wrote " << outputs.sheet->string() << '\n';
    writePage(true);
    out << '\n' << table;
    if (!result.sequence.mp4Error.empty()) {
        sayError(err) << result.sequence.mp4Error << '\n';
        return static_cast<int>(ExitCode::IoError);
    }
    return static_cast<int>(ExitCode::Ok);
}

}  // namespace flypath
