#pragma once
/// A sampled camera path as files other tools read (docs/blender.md, "`flypath export`"): a
/// Python script for Blender (blender_camera_script.h), Nuke's .chan (chan_file.h) and glTF
/// 2.0 (gltf_file.h). Every pose changes frame through blender/camera_frames.h. flypath frame
/// i becomes frame i + frameOffset.

#include <string>
#include <vector>

#include "path/camera_path.h"

namespace flypath {

struct CameraExport {
    const CameraPath* path = nullptr;  ///< fps, size and file name
    std::vector<Pose> poses;           ///< every frame, as sampleTrack gives them
    std::string orientationName;       ///< for the header
    int frameOffset = 0;               ///< flypath frame i is frame i + frameOffset
};

/// The largest change of the field of view over the frames, in degrees (0: constant).
double fovRange(const std::vector<Pose>& poses);

/// A number as the exported files write it: exact, and never "-0".
std::string exportNumber(double value);

}  // namespace flypath
