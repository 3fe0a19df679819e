#pragma once
/// `check --clearance` through Blender (docs/clearance.md, "Blender"): the probe script of
/// blender/clearance_probe.h run headless like a render (`blender -b --factory-startup -Y
/// -t 1`, in a private folder), the points split into a few consecutive chunks, one Blender
/// process per chunk across the cores, and each point's distance, inside and nearest object
/// read back from its results file.

#include <functional>
#include <iosfwd>
#include <string>
#include <vector>

#include "path/camera_path.h"
#include "path/clearance.h"

namespace flypath {

struct BlenderClearanceOptions {
    std::string blender = "blender";  ///< program name or path
    bool verbose = false;             ///< one line on `err` saying how the points were probed
};

/// Points one Blender process probes at least before another is started: Blender's
/// start-up with a scene (about 1-3.5 s here) is worth a second process only when each
/// gets this many (measured, docs/clearance.md: about 3 ms a point on the gallery).
inline constexpr std::size_t kMinPointsPerBlender = 200;

/// The clearance of every point of `path` (a .blend scene, `path.blenderScene`). Throws
/// Error(ToolMissing) without Blender, Error(BadInput) when Blender cannot open the scene,
/// Error(IoError) when Blender fails (its error lines) or leaves a point out,
/// InternalError on a malformed result line, Error(Interrupted) once `interrupted` says
/// so (every Blender stopped, the private folder removed).
std::vector<ClearanceSample> blenderClearance(const CameraPath& path,
                                              const std::vector<ClearancePoint>& points,
                                              const BlenderClearanceOptions& options,
                                              const std::function<bool()>& interrupted,
                                              std::ostream& err);

}  // namespace flypath
