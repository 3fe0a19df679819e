#pragma once
/// The Blender side of `check --clearance` (docs/clearance.md): the script that casts
/// path/clearance_fan.h's rays with `scene.ray_cast` on the evaluated depsgraph at each
/// point's frame (scripts/clearance_probe.py), the probe file it reads (points and rays
/// in Blender's frame, camera_frames.h) and the results it writes back.

#include <string>
#include <vector>

#include "path/clearance.h"

namespace flypath::blender {

/// scripts/clearance_probe.py, whole:
/// `blender -b -Y SCENE.blend --python FILE --python-exit-code 1 -- PROBES RESULTS SCENE.blend`.
std::string clearanceProbeScript();

/// The probe file for `points` (JSON): the fan and the refinement's axes turned into
/// Blender's frame, the refinement's constants, and each point's index, Blender frame and
/// subframe (frame_set(frame, subframe): flypath frame f is Blender frame f, as the render
/// driver sets it) and position in Blender's frame.
std::string clearanceProbeInput(const std::vector<ClearancePoint>& points);

/// One point's result: the distance in scene units (the frame change keeps lengths),
/// infinite when no ray met a surface, and the nearest object's name exactly (any bytes).
struct BlenderProbeResult {
    std::size_t index = 0;
    double distance = 0.0;
    bool inside = false;
    std::string object;
};

/// What the script wrote: its results, or the error it stopped at (Blender could not open
/// the scene).
struct BlenderProbeResults {
    std::string error;
    std::vector<BlenderProbeResult> results;
};

/// Reads the script's results; a line that is not one of its records throws
/// InternalError with the line (the script is flypath's own).
BlenderProbeResults parseClearanceResults(const std::string& text);

}  // namespace flypath::blender
