// libFuzzer target: a path file's bytes through the whole loader (YAML parse,
// schema, key checks, the checks of every orientation mode), every
// diagnostic formatted as `check` prints it, and for a valid path a few
// sampled frames under every mode, which must be finite. Any crash, leak, UB report or
// input slower than the runner's -timeout is a bug (fuzz/README.md).
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "path/path_file.h"
#include "path/sampling.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string text(reinterpret_cast<const char*>(data), size);
    // A file name in a folder that does not exist, so that `scene:` never
    // resolves to a real file whatever the input says.
    const flypath::PathLoadResult result =
        flypath::parsePathText(text, "/nonexistent-fuzz-dir/path.yaml");
    std::size_t length = 0;
    for (const flypath::Diagnostic& d : result.diagnostics)
        length += flypath::formatDiagnostic(d).size();
    if (!flypath::hasErrors(result.diagnostics)) {
        // A valid path: the checks `sample --orientation` and `compare` run
        // for the modes the file does not name, then a few frames of every
        // mode that accepts the path. A valid path must sample to finite
        // numbers (PathLimits): anything else is a bug, reported as a crash.
        for (const flypath::OrientationMode mode : flypath::allOrientationModes()) {
            const std::vector<flypath::Diagnostic> checks =
                flypath::checkPathForMode(result.path, mode);
            for (const flypath::Diagnostic& d : checks)
                length += flypath::formatDiagnostic(d).size();
            if (flypath::hasErrors(checks))
                continue;
            const flypath::PathSampler sampler(result.path, mode);
            const int frames = sampler.frameCount();
            constexpr int kSampled = 16;
            for (int i = 0; i < kSampled && i < frames; ++i) {
                const int frame = static_cast<int>(static_cast<long long>(i) * (frames - 1) /
                                                   std::max(1, std::min(frames, kSampled) - 1));
                const flypath::Pose pose = sampler.pose(frame);
                const double sum = pose.time + pose.position.x + pose.position.y + pose.position.z +
                                   pose.orientation.w + pose.orientation.x + pose.orientation.y +
                                   pose.orientation.z + pose.fov;
                if (!std::isfinite(sum))
                    __builtin_trap();
            }
        }
    }
    return length == static_cast<std::size_t>(-1);  // keeps the work observable; always 0
}
