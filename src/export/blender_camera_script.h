#pragma once
/// `flypath export --format blender` (and emit's camera.py for a Blender path): a Python
/// script that keys flypath's camera in Blender. Its fixed part is scripts/blender_camera.py.

#include <string>
#include <string_view>

#include "export/camera_export.h"

namespace flypath {

/// A Python script for `blender -b [SCENE.blend] --python FILE [-- --save OUT.blend]`:
/// creates or updates the camera object `flypath_camera` (no parent, constraints or delta
/// transforms), keys location, rotation_quaternion and lens on every frame with LINEAR
/// interpolation, sets sensor_fit HORIZONTAL with a 36 mm sensor, the render size (100 %,
/// square pixels), fps and fps_base, frame_start and frame_end, and makes it the scene's
/// camera. `--save OUT.blend` saves the result.
std::string blenderCameraScript(const CameraExport& camera);

/// scripts/blender_camera.py (embedded): the script's main(), after its data and
/// blender/blender_scripts.h's flypathCameraPython().
std::string_view blenderCameraPythonBody();

}  // namespace flypath
