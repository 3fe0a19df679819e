#pragma once
/// A Blender camera's dump (camera_import.h) as a flypath path file in POV-Ray's frame, with
/// the keys at the camera's keyframes, and how far flypath's sampling of that file is from
/// Blender's own per-frame poses (`flypath import`; docs/blender.md, "`flypath import`").

#include <string>
#include <vector>

#include "blender/camera_import.h"
#include "path/camera_path.h"

namespace flypath::blender {

/// How far a path's sampling is from Blender's per-frame poses (flypath frame i against
/// Blender frame first + i).
struct ImportDeviation {
    int frames = 0;
    double position = 0.0;  ///< scene units
    double pathSize = 0.0;  ///< diagonal of the box around the positions
    double angle = 0.0;     ///< degrees
    double fov = 0.0;       ///< degrees
};

struct ImportedPath {
    std::string yaml;
    std::vector<std::string> warnings;  ///< what could not be carried, with the deviation
    ImportDeviation deviation;
    int keys = 0;
    std::string orientation;  ///< the mode written
};

/// The path file for `dump`: keys at its keyframes (or, with everyFrame, at every frame
/// from world poses, `slerp` and `linear`), `source` named in the header comment.
ImportedPath importedPath(const CameraDump& dump, bool everyFrame, const std::string& source);

/// The deviation of `poses` (sampled from the imported path) from the dump's frames.
ImportDeviation deviationFromBlender(const CameraDump& dump, const std::vector<Pose>& poses);

}  // namespace flypath::blender
