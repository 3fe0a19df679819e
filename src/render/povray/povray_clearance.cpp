#include "render/povray/povray_clearance.h"

#include <chrono>
#include <memory>
#include <ostream>

#include "core/atomic_file.h"
#include "core/child_process.h"
#include "core/error.h"
#include "core/messages.h"
#include "core/number_format.h"
#include "core/scratch_folder.h"
#include "core/usable_cpus.h"
#include "pov/clearance_probe.h"
#include "pov/scene_dependencies.h"
#include "render/output_layout.h"
#include "render/povray/povray.h"
#include "render/povray/povray_library.h"
#include "render/render_options.h"

namespace flypath {

namespace fs = std::filesystem;

namespace {

/// One povray process: its points and its files.
struct ProbeChunk {
    std::vector<ClearancePoint> points;
    std::string scene;  ///< relative to the probe folder
    fs::path log;
    std::unique_ptr<ChildProcess> process;
};

/// Consecutive runs of `points`, `chunks` of them as even as can be (at least 2 points
/// each under ProbeTiming::Animated, whose loop needs two clocks).
std::vector<ProbeChunk> splitPoints(const std::vector<ClearancePoint>& points, std::size_t chunks,
                                    ProbeTiming timing) {
    const std::size_t least = timing == ProbeTiming::Animated ? 2 : 1;
    std::vector<ProbeChunk> result;
    for (std::vector<ClearancePoint>& run :
         splitClearancePoints(points, std::min(chunks, points.size() / least)))
        result.push_back({std::move(run), {}, {}, nullptr});
    return result;
}

std::vector<std::string> probeArguments(const fs::path& povray, const ProbeChunk& chunk,
                                        const PovrayLibrary& library, ProbeTiming timing) {
    const ClearancePoint& first = chunk.points.front();
    const ClearancePoint& last = chunk.points.back();
    std::vector<std::string> args = {povray.string(),
                                     "-D",
                                     "-F",
                                     "+W1",
                                     "+H1",
                                     "-A",
                                     "+I" + chunk.scene,
                                     library.iniFile().string(),
                                     "+WT1"};
    if (timing == ProbeTiming::Static) {
        args.push_back("+K" + exactNumber(first.time, "a povray command line"));
    } else {
        args.push_back("+KFI" + std::to_string(first.index));
        args.push_back("+KFF" + std::to_string(last.index));
        args.push_back("+KI" + exactNumber(first.time, "a povray command line"));
        args.push_back("+KF" + exactNumber(last.time, "a povray command line"));
    }
    return args;
}

/// The chunk's results, one per point, from its finished process's log.
void readResults(const ProbeChunk& chunk, const CameraPath& path, const PovrayLibrary& library,
                 std::vector<ClearanceSample>& samples) {
    const std::string log = tryReadWholeFile(chunk.log).value_or("");
    const ExitStatus& status = chunk.process->status();
    if (!status.ok()) {
        if (log.find(kNoGeometryMarker) != std::string::npos)
            throw Error(ExitCode::BadInput,
                        path.scene.string() +
                            " declares no flypath_geometry: --clearance measures the distance to "
                            "the scene's solid objects, which the scene names as one object, "
                            "`#declare flypath_geometry = union { ... }` (then `object { "
                            "flypath_geometry }` to show it); docs/clearance.md");
        std::string lines;
        for (const std::string& line : povrayErrorLines(log))
            lines += "\n  " + library.withRealFolder(line);
        throw Error(ExitCode::IoError, "povray failed probing the clearance of points " +
                                           std::to_string(chunk.points.front().index) + "-" +
                                           std::to_string(chunk.points.back().index) + " (" +
                                           status.describe() + ")" + lines);
    }
    std::vector<bool> seen(chunk.points.size(), false);
    const std::size_t first = chunk.points.front().index;
    for (const ProbeResult& r : parseProbeResults(log)) {
        if (r.index < first || r.index - first >= chunk.points.size())
            continue;
        seen[r.index - first] = true;
        samples[r.index].distance = r.distance;
        samples[r.index].inside = r.inside;
    }
    for (std::size_t i = 0; i < seen.size(); ++i)
        if (!seen[i])
            throw Error(ExitCode::IoError, "povray gave no clearance for point " +
                                               std::to_string(first + i) +
                                               " (its log: " + chunk.log.string() + ")");
}

}  // namespace

std::vector<ClearanceSample> povrayClearance(const CameraPath& path,
                                             const std::vector<ClearancePoint>& points,
                                             const PovrayClearanceOptions& options,
                                             const std::function<bool()>& interrupted,
                                             std::ostream& err) {
    const fs::path povray = requirePovray(options.povray);
    const ProbeTiming timing = sceneUsesTime(sceneDependencies(path.scene, povrayLibraryPaths()))
                                   ? ProbeTiming::Animated
                                   : ProbeTiming::Static;
    const ScratchFolder folder("flypath-clearance", "the clearance probes");
    const OutputLayout layout(folder.path());
    const PovrayLibrary library(layout, path.scene.parent_path());
    // A static scene is parsed once per process, which then probes its points back to back:
    // a process per core. Under the animation loop POV-Ray idles between points as between
    // frames, so as many processes as `render` runs (render_options.h).
    const std::size_t cores = static_cast<std::size_t>(usableCpuCount());
    std::vector<ProbeChunk> chunks = splitPoints(
        points, timing == ProbeTiming::Static ? cores : cores * kDefaultProcessesPerCore, timing);
    for (std::size_t c = 0; c < chunks.size(); ++c) {
        ProbeChunk& chunk = chunks[c];
        chunk.scene = "probe_" + std::to_string(c) + ".pov";
        chunk.log = folder.path() / ("probe_" + std::to_string(c) + ".log");
        writeFileAtomically(folder.path() / chunk.scene,
                            clearanceProbeText(chunk.points, path.scene.filename().string(), timing,
                                               path.keys.front().time, path.fps));
    }
    if (options.verbose)
        say(err) << "check: probing " << points.size() << " points with " << kProbeDirections
                 << " rays each in " << chunks.size() << " povray processes ("
                 << (timing == ProbeTiming::Static ? "the scene does not use time: one parse each"
                                                   : "the scene uses time: each point at its own "
                                                     "clock")
                 << ")\n";
    std::vector<ChildProcess*> running;
    for (ProbeChunk& chunk : chunks) {
        ChildProcess::Spec spec;
        spec.argv = probeArguments(povray, chunk, library, timing);
        spec.workingDir = folder.path();
        spec.outputFile = chunk.log;
        chunk.process = std::make_unique<ChildProcess>(spec);
        running.push_back(chunk.process.get());
    }
    if (!waitOrStopChildren(running, interrupted))
        throw Error(ExitCode::Interrupted, "interrupted while povray probed the clearance");
    std::vector<ClearanceSample> samples = unmeasuredSamples(points);
    for (const ProbeChunk& chunk : chunks)
        readResults(chunk, path, library, samples);
    return samples;
}

}  // namespace flypath
