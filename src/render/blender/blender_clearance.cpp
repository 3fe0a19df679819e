#include "render/blender/blender_clearance.h"

#include <algorithm>
#include <chrono>
#include <memory>
#include <ostream>

#include "blender/blender_tool.h"
#include "blender/clearance_probe.h"
#include "core/atomic_file.h"
#include "core/child_process.h"
#include "core/error.h"
#include "core/messages.h"
#include "core/scratch_folder.h"
#include "core/usable_cpus.h"
#include "path/clearance_fan.h"
#include "render/blender/blender_backend.h"

namespace flypath {

namespace fs = std::filesystem;

namespace {

/// One Blender process: its points and its files.
struct ProbeChunk {
    std::vector<ClearancePoint> points;
    fs::path probes, results, log;
    std::unique_ptr<ChildProcess> process;
};

std::vector<ProbeChunk> splitPoints(const std::vector<ClearancePoint>& points, std::size_t cores) {
    std::vector<ProbeChunk> result;
    for (std::vector<ClearancePoint>& run :
         splitClearancePoints(points, std::min(cores, points.size() / kMinPointsPerBlender)))
        result.push_back({std::move(run), {}, {}, {}, nullptr});
    return result;
}

/// The error lines of a Blender log (diagnoseBlenderLog), each on a line of its own.
std::string errorLines(const FailureDiagnosis& diagnosis) {
    std::string lines;
    for (const std::string& line : diagnosis.errorLines)
        lines += "\n  " + line;
    return lines;
}

void readResults(const ProbeChunk& chunk, const CameraPath& path,
                 std::vector<ClearanceSample>& samples) {
    const ExitStatus& status = chunk.process->status();
    const std::string range = std::to_string(chunk.points.front().index) + "-" +
                              std::to_string(chunk.points.back().index);
    const FailureDiagnosis diagnosis = diagnoseBlenderLog(tryReadWholeFile(chunk.log).value_or(""));
    if (!status.ok() && diagnosis.blamesScene)
        throw Error(ExitCode::BadInput, path.blenderScene.string() +
                                            ": Blender cannot read it as a .blend file" +
                                            errorLines(diagnosis));
    if (!status.ok())
        throw Error(ExitCode::IoError, "Blender failed probing the clearance of points " + range +
                                           " (" + status.describe() + ")" + errorLines(diagnosis));
    const std::optional<std::string> text = tryReadWholeFile(chunk.results);
    if (!text)
        throw Error(ExitCode::IoError,
                    "Blender wrote no clearance for points " + range + errorLines(diagnosis));
    const blender::BlenderProbeResults parsed = blender::parseClearanceResults(*text);
    if (!parsed.error.empty())
        throw Error(ExitCode::BadInput, path.blenderScene.string() + ": " + parsed.error);
    std::vector<bool> seen(chunk.points.size(), false);
    const std::size_t first = chunk.points.front().index;
    for (const blender::BlenderProbeResult& r : parsed.results) {
        if (r.index < first || r.index - first >= chunk.points.size() || seen[r.index - first])
            throw InternalError("Blender's clearance results name point " +
                                std::to_string(r.index) + " outside its chunk " + range +
                                " or twice");
        seen[r.index - first] = true;
        ClearanceSample& s = samples[r.index];
        s.distance = r.distance;
        s.inside = r.inside;
        s.object = r.object;
    }
    for (std::size_t i = 0; i < seen.size(); ++i)
        if (!seen[i])
            throw Error(ExitCode::IoError,
                        "Blender gave no clearance for point " + std::to_string(first + i));
}

}  // namespace

std::vector<ClearanceSample> blenderClearance(const CameraPath& path,
                                              const std::vector<ClearancePoint>& points,
                                              const BlenderClearanceOptions& options,
                                              const std::function<bool()>& interrupted,
                                              std::ostream& err) {
    const fs::path blender = blender::findBlender(options.blender);
    const fs::path blend = fs::absolute(path.blenderScene);
    const ScratchFolder folder("flypath-clearance", "the clearance probes");
    const fs::path script = folder.path() / "clearance_probe.py";
    writeFileAtomically(script, blender::clearanceProbeScript());
    std::vector<ProbeChunk> chunks =
        splitPoints(points, static_cast<std::size_t>(usableCpuCount()));
    if (options.verbose)
        say(err) << "check: probing " << points.size() << " points with " << kProbeDirections
                 << " rays each in " << chunks.size()
                 << " Blender processes (scene.ray_cast at each point's frame)\n";
    std::vector<ChildProcess*> running;
    for (std::size_t c = 0; c < chunks.size(); ++c) {
        ProbeChunk& chunk = chunks[c];
        const std::string stem = "probe_" + std::to_string(c);
        chunk.probes = folder.path() / (stem + ".json");
        chunk.results = folder.path() / (stem + "_results.txt");
        chunk.log = folder.path() / (stem + ".log");
        writeFileAtomically(chunk.probes, blender::clearanceProbeInput(chunk.points));
        ChildProcess::Spec spec;
        // One thread each: the probe is Python casting one ray at a time.
        spec.argv = blender::blenderCommand(
            blender, {"-t", "1", blend.string(), "--python", script.string(), "--python-exit-code",
                      "1", "--", chunk.probes.string(), chunk.results.string(), blend.string()});
        spec.workingDir = folder.path();
        spec.outputFile = chunk.log;
        chunk.process = std::make_unique<ChildProcess>(spec);
        running.push_back(chunk.process.get());
    }
    if (!waitOrStopChildren(running, interrupted))
        throw Error(ExitCode::Interrupted, "interrupted while Blender probed the clearance");
    std::vector<ClearanceSample> samples = unmeasuredSamples(points);
    for (const ProbeChunk& chunk : chunks)
        readResults(chunk, path, samples);
    return samples;
}

}  // namespace flypath
