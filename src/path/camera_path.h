#pragma once
/// The validated camera path: what a path file means once loaded, and the
/// per-frame poses sampled from it. Every later stage (scene emission,
/// rendering, reports) starts from these types.

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/error.h"
#include "rotation/euler.h"
#include "rotation/orientation_track.h"
#include "rotation/quaternion.h"

namespace flypath {

enum class PositionMode { CatmullRom, Centripetal, Linear };
enum class SpeedMode { Keyed, Constant };

std::string_view toString(PositionMode mode);
std::string_view toString(SpeedMode mode);

/// How a key's orientation was written in the file.
enum class OrientationForm { LookAt, Quaternion, Euler, AxisAngle };

struct Keyframe {
    double time = 0.0;  ///< seconds (a `frame: N` key is converted at load)
    Vec3 position{0.0};
    Quat orientation = identityQuat();  ///< always set, whatever the form
    OrientationForm form = OrientationForm::Quaternion;
    std::optional<Vec3> lookAt;               ///< set for look_at keys
    Vec3 up{0.0, 1.0, 0.0};                   ///< only meaningful with lookAt
    std::optional<EulerSequence> eulerOrder;  ///< set for euler keys
    EulerAngles eulerDegrees{0.0};            ///< as written, for euler keys
    double fov = 60.0;                        ///< horizontal degrees
    SourceLocation where;                     ///< the key's `-` in the file
};

struct CameraPath {
    std::filesystem::path file;  ///< the path file it came from (may be empty)
    double fps = 24.0;
    int width = 320;
    int height = 240;
    std::filesystem::path scene;  ///< absolute or relative to cwd; empty if none
    OrientationMode orientation = OrientationMode::Squad;
    PositionMode position = PositionMode::CatmullRom;
    SpeedMode speed = SpeedMode::Keyed;
    /// Order for `orientation: euler`: as written, else the first Euler key's
    /// order, else YXZ.
    EulerSequence eulerOrder{{1, 0, 2}, true};
    std::vector<Keyframe> keys;  ///< at least 2, strictly increasing times
};

/// One camera pose at one frame: what a scene file needs.
struct Pose {
    int frame = 0;
    double time = 0.0;
    Vec3 position{0.0};
    Quat orientation = identityQuat();
    double fov = 60.0;
};

}  // namespace flypath
