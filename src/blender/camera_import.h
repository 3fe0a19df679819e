#pragma once
/// Reading an animated Blender camera (`flypath import`; docs/blender.md, "`flypath import`").
/// Blender itself reads the .blend: cameraReaderScript() (scripts/read_camera.py) runs inside
/// `blender -b SCENE.blend --python` and writes a plain-text dump (one record per line) that
/// parseCameraDump() reads; imported_path.h turns it into a path file.

#include <string>
#include <vector>

#include "rotation/quaternion.h"

namespace flypath::blender {

/// The frames import reads at most: every whole frame from the first key to the last is
/// walked in Blender (measured: keys at frames 1 and 1e6 ran past 120 s), so a longer range
/// is refused (exit 2) before it is walked.
inline constexpr int kMaxImportFrames = 100000;

/// The Python script:
/// `blender -b SCENE.blend --python FILE -- DUMP SCENE.blend kMaxImportFrames [CAMERA]`.
std::string cameraReaderScript();

/// What the script found, in Blender's frame.
struct CameraDump {
    std::string error;  ///< non-empty: the script could not read a camera (the message)
    double fps = 24.0;  ///< fps / fps_base
    int width = 320, height = 240;
    std::string camera;
    std::string rotationMode;  ///< QUATERNION, XYZ, ..., AXIS_ANGLE
    bool worldOnly = false;    ///< parented, constrained, delta transforms or drivers
    std::string locationKeys;  ///< the keyframes' interpolations: LINEAR, BEZIER, ...; "" none
    std::string rotationKeys;  ///< comma-separated when mixed
    std::string lensKeys;
    std::vector<std::string> notes;  ///< what the script saw that a path cannot carry
    struct Key {
        double frame = 0.0;
        Vec3 location{0.0};
        glm::dvec4 rotation{0.0};  ///< quaternion (w, x, y, z), or Euler (a, b, c, 0) degrees
        double fov = 60.0;         ///< horizontal degrees as rendered
    };
    std::vector<Key> keys;  ///< at the camera's keyframes (world poses when worldOnly)
    struct Frame {
        int frame = 0;
        Vec3 location{0.0};
        Mat3 rotation{1.0};  ///< matrix_world's rotation (columns: local X, Y, Z)
        double fov = 60.0;
    };
    std::vector<Frame> frames;  ///< every whole frame from the first key to the last
};

/// Parses the script's dump; throws Error(InternalError) on a malformed line (a bug).
CameraDump parseCameraDump(const std::string& text);

}  // namespace flypath::blender
