#pragma once
/// The Python that flypath hands Blender, kept as files in src/blender/scripts/ and embedded at
/// build time (flypath_embed_files in src/CMakeLists.txt; tests/scripts.cmake compiles each).

#include <string_view>

namespace flypath::blender {

/// scripts/flypath_camera.py: the camera object `flypath_camera` and what makes its pose
/// exactly the one given (flypath_camera, prepare_camera, set_render_size). Shared by the
/// render driver and `export --format blender`'s script; both define SENSOR_WIDTH before it.
std::string_view flypathCameraPython();

/// scripts/render_driver.py: the render driver's main(), after flypathCameraPython().
std::string_view renderDriverPython();

/// scripts/read_camera.py: `import`'s camera reader, whole.
std::string_view readCameraPython();

/// scripts/clearance_probe.py: `check --clearance`'s probe, whole (blender/clearance_probe.h).
std::string_view clearanceProbePython();

}  // namespace flypath::blender
