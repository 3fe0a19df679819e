#include "commands/clearance_check.h"

#include <ostream>
#include <system_error>

#include "core/atomic_file.h"
#include "core/error.h"
#include "path/clearance.h"
#include "render/blender/blender_clearance.h"
#include "render/interrupt_signals.h"
#include "render/povray/povray_clearance.h"

namespace flypath {

ClearanceCurve measureClearance(const CameraPath& path, const ClearanceCheckOptions& options,
                                std::ostream& err) {
    const Renderer renderer = chooseRenderer(path, options.renderer);
    if (renderer == Renderer::Povray && path.scene.empty())
        throw Error(ExitCode::BadInput, path.file.string() +
                                            ": --clearance needs the path's scene (`scene:`), "
                                            "whose geometry it measures against");
    // Caught from here on: a SIGINT or SIGTERM stops every renderer and removes the probes.
    InterruptSignals signals;
    const std::vector<ClearancePoint> points = clearancePoints(path, options.steps);
    ClearanceCurve curve;
    curve.limit = options.limit;
    curve.steps = options.steps;
    const auto interrupted = [&] { return signals.take() != 0; };
    curve.samples =
        renderer == Renderer::Blender
            ? blenderClearance(path, points, {options.blender, options.verbose}, interrupted, err)
            : povrayClearance(path, points, {options.povray, options.verbose}, interrupted, err);
    return curve;
}

int reportClearance(const CameraPath& path, const ClearanceCurve& curve,
                    const ClearanceCheckOptions& options, std::ostream& out) {
    const std::vector<ClearanceRun> runs = clearanceRuns(path, curve.samples, curve.limit);
    printClearanceReport(out, path, curve.samples, runs, curve.limit, curve.steps);
    if (!options.csvFile.empty()) {
        writeFileAtomically(options.csvFile, clearanceCsv(curve.samples));
        out << "wrote every point's clearance to " << options.csvFile.string() << "\n";
    }
    return static_cast<int>(runs.empty() ? ExitCode::Ok : ExitCode::Warnings);
}

ClearanceCurve clearanceBeforeRender(const CameraPath& path, const ClearanceCheckOptions& options,
                                     const std::filesystem::path& reportDir, std::ostream& out,
                                     std::ostream& err) {
    ClearanceCurve curve = measureClearance(path, options, err);
    reportClearance(path, curve, options, out);
    std::error_code ec;
    std::filesystem::create_directories(reportDir, ec);
    if (ec)
        throw Error(ExitCode::IoError, "cannot create " + reportDir.string() + ": " + ec.message());
    writeFileAtomically(reportDir / kClearanceCsvFile, clearanceCsv(curve.samples));
    return curve;
}

int checkClearance(const CameraPath& path, const ClearanceCheckOptions& options, std::ostream& out,
                   std::ostream& err) {
    return reportClearance(path, measureClearance(path, options, err), options, out);
}

}  // namespace flypath
