#pragma once
/// The render driver: the Python that renders a run of frames in one Blender process, for
/// `flypath render` (render/blender_backend.h) and emit's render.sh (docs/blender.md).

#include <string>

#include "path/camera_path.h"
#include "path/shutter.h"

namespace flypath::blender {

/// One frame's pose for the render driver (and the frame's hash): a Python line
/// `POSE = (x, y, z, qw, qx, qy, qz, lens)` in Blender's frame, after a comment; a pose with
/// a lens adds `focus_distance, aperture_fstop, samples` (camera_frames.h's BlenderDof).
/// A pose with sub-frames (the path's `shutter`) adds `SHUTTER = S` (frames) and
/// `SUBFRAMES = ((offset, x, y, z, qw, qx, qy, qz, lens), ...)`, the camera's keys while the
/// shutter is open (camera_frames.h's BlenderMotionBlur), for which `fps` and `shutter` are
/// the path's.
std::string blenderFrameText(const Pose& pose, double fps = 0.0,
                             const ShutterSettings& shutter = {});

/// The render driver: `blender -b -Y SCENE.blend --python FILE -- CHUNK ENGINE SAMPLES W H`
/// sets the engine (workbench, eevee, cycles: CPU, denoising off; SAMPLES for eevee and
/// cycles), the size, 8-bit RGB PNG, puts `flypath_camera` (created if missing, its
/// animation cleared) at each frame's pose, frame_set(frame) for the scene's own animation,
/// and writes each image to the path CHUNK names, in order.
std::string blenderRenderScript();

}  // namespace flypath::blender
