#include "commands/compare_command.h"

#include <set>
#include <string>

#include "commands/report_pages.h"
#include "core/error.h"
#include "image/comparison_sequence.h"
#include "image/frame_sequence.h"
#include "path/path_file.h"
#include "path/sampling.h"
#include "path/suggest.h"
#include "render/output_layout.h"
#include "report/motion_report.h"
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
    std::vector<Diagnostic> warnings;
    const CameraPath path = loadPathFileOrThrow(options.pathFile, &warnings);
    printDiagnostics(err, warnings);
    const fs::path outDir = compareOutDir(options);
    const fs::path reportDir = outDir / CompareFiles::reportDir;

    // The report needs only the sampled poses: it comes first and stands even
    // when rendering fails.
    const MotionReport report = measurePathMotion(path, modes);
    const std::vector<ModeSummary> summary = writeMotionReport(report, reportDir);
    out << "wrote the motion report to " << reportDir.string() << '\n';
    const std::string table = formatSummaryTable(summary);
    const auto writePage = [&](bool rendered) {
        out << "wrote the report page "
            << writeComparePage(path, report, summary, outDir, rendered).string() << '\n';
    };
    if (options.noRender) {
        writePage(false);
        out << '\n' << table;
        return static_cast<int>(ExitCode::Ok);
    }

    std::vector<ComparedMode> compared;
    std::vector<fs::path> earlier;
    for (OrientationMode mode : modes) {
        const std::string name(toString(mode));
        const std::vector<Pose> poses = sampleTrack(path, mode);
        ModeRenderRequest request;
        request.path = &path;
        request.mode = mode;
        request.poses = &poses;
        request.outDir = outDir / name;
        request.reuseFrom = earlier;
        out << "== " << name << " -> " << request.outDir.string() << '\n';
        const ModeRenderOutcome outcome = render(request, out, err);
        out << name << ": rendered " << outcome.rendered << ", reused from an earlier mode "
            << outcome.reused << ", unchanged " << (outcome.skipped - outcome.reused) << ", failed "
            << outcome.failed << '\n';
        if (outcome.interrupted)
            return static_cast<int>(ExitCode::Interrupted);
        if (outcome.failed > 0) {
            err << "flypath: error: " << outcome.failed << " frame(s) of " << name
                << " failed; the report is written, the side-by-side sequence is not\n";
            writePage(false);
            out << '\n' << table;
            return static_cast<int>(ExitCode::FramesFailed);
        }
        compared.push_back({name, OutputLayout(request.outDir).framesDir()});
        earlier.push_back(request.outDir);
    }

    SequenceOutputs outputs;
    outputs.fps = path.fps;
    outputs.startTime = report.times.front();
    outputs.gif = outDir / CompareFiles::gif;
    outputs.sheet = outDir / CompareFiles::sheet;
    if (!options.noMp4)
        outputs.mp4 = outDir / CompareFiles::mp4;
    outputs.sheetOptions = options.sheetOptions;
    const ComparisonResult result = writeComparisonSequence(
        compared, report.frames, report.times, outDir / CompareFiles::sideBySideDir, outputs, err,
        outDir / CompareFiles::heatmapsDir);
    writeDifferenceCsv(result, compared.front().name, reportDir / CompareFiles::imageDifferenceCsv);

    out << "wrote " << report.frames.size() << " side-by-side frames to "
        << (outDir / CompareFiles::sideBySideDir).string() << '\n';
    if (result.sequence.gif)
        out << "wrote " << outputs.gif->string() << '\n';
    if (result.sequence.mp4Written)
        out << "wrote " << outputs.mp4->string() << '\n';
    if (result.sequence.sheetWritten)
        out << "wrote " << outputs.sheet->string() << '\n';
    writePage(true);
    out << '\n' << table;
    if (!result.sequence.mp4Error.empty()) {
        err << "flypath: error: " << result.sequence.mp4Error << '\n';
        return static_cast<int>(ExitCode::IoError);
    }
    return static_cast<int>(ExitCode::Ok);
}

}  // namespace flypath
