#pragma once
/// A sampled camera path as files other tools read (docs/blender.md, "`flypath export`"): a Python
/// script for Blender, Nuke's .chan, and glTF 2.0. Every pose changes frame through
/// camera_frames.h. flypath frame i becomes frame i + frameOffset.

#include <string>
#include <vector>

#include "path/camera_path.h"

namespace flypath::blender {

/// Blender's scene frame rate: fps / fps_base with an integer fps (29.97 is 30 / 1.001).
struct BlenderFrameRate {
    int fps = 24;
    double fpsBase = 1.0;
};
/// fps rounded to a whole number (at least 1), fps_base = that / fps.
BlenderFrameRate blenderFrameRate(double fps);

/// Blender's largest frame number (MAXFRAME in Blender 3.4).
inline constexpr int kMaxBlenderFrame = 1048574;

struct CameraExport {
    const CameraPath* path = nullptr;  ///< fps, size and file name
    std::vector<Pose> poses;           ///< every frame, as sampleTrack gives them
    std::string orientationName;       ///< for the header
    int frameOffset = 0;               ///< flypath frame i is frame i + frameOffset
};

/// A Python script for `blender -b [SCENE.blend] --python FILE [-- --save OUT.blend]`:
/// creates or updates the camera object `flypath_camera` (no parent, constraints or delta
/// transforms), keys location, rotation_quaternion and lens on every frame with LINEAR
/// interpolation, sets sensor_fit HORIZONTAL with a 36 mm sensor, the render size (100 %,
/// square pixels), fps and fps_base, frame_start and frame_end, and makes it the scene's
/// camera. `--save OUT.blend` saves the result.
std::string blenderCameraScript(const CameraExport& camera);

/// One frame's pose for the render driver (and the frame's hash): a Python line
/// `POSE = (x, y, z, qw, qx, qy, qz, lens)` in Blender's frame, after a comment.
std::string blenderFrameText(const Pose& pose);

/// The render driver: `blender -b -Y SCENE.blend --python FILE -- CHUNK ENGINE SAMPLES W H`
/// sets the engine (workbench, eevee, cycles: CPU, denoising off; SAMPLES for eevee and
/// cycles), the size, 8-bit RGB PNG, puts `flypath_camera` (created if missing, its
/// animation cleared) at each frame's pose, frame_set(frame) for the scene's own animation,
/// and writes each image to the path CHUNK names, in order.
std::string blenderRenderScript();

/// The sensor that makes a .chan importer reproduce the horizontal fov: 36 mm wide, as
/// tall as the picture's proportions make it (36 x 27 for 4:3).
struct ChanSensor {
    double widthMm = 36.0;
    double heightMm = 27.0;
};
ChanSensor chanSensor(int width, int height);

/// Nuke .chan: one line per frame, `frame tx ty tz rx ry rz vfov`, in the Y-up right-handed
/// frame (camera looking -Z), rotations in degrees in the order XYZ as Blender's importer
/// reads it (R = Rz Ry Rx; made continuous from frame to frame), and the vertical field of
/// view in degrees. No header: Nuke reads numbers only.
std::string chanText(const CameraExport& camera);

/// glTF 2.0 (JSON, its buffer inline as a base64 data URI): one perspective camera on
/// the node `flypath_camera`, an animation `flypath` with LINEAR translation and rotation
/// samplers (Y up, right-handed, camera looking -Z) at times (i + frameOffset) / fps,
/// so that an importer at the path's fps puts flypath frame i on frame i + frameOffset.
/// The camera's yfov is the first frame's: core glTF cannot animate it. Float32 throughout.
std::string gltfText(const CameraExport& camera);

/// The largest change of the field of view over the frames, in degrees (0: constant).
double fovRange(const std::vector<Pose>& poses);

}  // namespace flypath::blender
