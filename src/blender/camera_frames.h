#pragma once
/// The one place where flypath's poses change frame (docs/blender.md, "The mapping"):
/// POV-Ray's frame (left-handed, +x right, +y up, +z forward; the camera looks
/// along local +z with local +y up) to and from
/// - Blender's (right-handed, Z up; a camera looks along local -Z, local +Y up), and
/// - the Y-up right-handed frame of glTF 2.0 and Nuke's .chan (camera looks -Z, +Y up).
/// and the field of view to and from a focal length.
///
/// Blender: a point maps by M, which swaps y and z (determinant -1, so a
/// handedness change with nothing mirrored in the picture: +x stays right, up
/// stays up, forward +z becomes +Y). A camera's rotation maps as
/// R_b = M R_p S with S = diag(1, 1, -1) (local +z forward becomes local -Z), a
/// proper rotation; the identity pose becomes Blender's camera rotated 90
/// degrees about X, looking along +Y. Both maps are their own inverses.
///
/// Y-up: a point maps by S (z negated) and a rotation as R_y = S R_p S.

#include <optional>
#include <vector>

#include "path/camera_path.h"
#include "path/shutter.h"
#include "rotation/euler.h"
#include "rotation/quaternion.h"

namespace flypath::blender {

/// (x, y, z) in POV-Ray's frame -> (x, z, y) in Blender's. Its own inverse.
Vec3 toBlenderPoint(const Vec3& pov);
Vec3 fromBlenderPoint(const Vec3& blender);

/// R_b = M R_p S: the columns of the result are Blender's images of the camera's
/// local X, Y, Z (right, up, backward). Its own inverse (M and S are involutions).
Mat3 toBlenderRotation(const Mat3& pov);
Mat3 fromBlenderRotation(const Mat3& blender);

/// The same rotation as a quaternion [w, x, y, z]:
/// q_b = sqrt(1/2) (w + x, w - x, -(y + z), z - y), and the same formula back.
Quat toBlenderQuat(const Quat& pov);
Quat fromBlenderQuat(const Quat& blender);

/// (x, y, z) in POV-Ray's frame -> (x, y, -z) in the Y-up frame (glTF, .chan).
Vec3 toYUpPoint(const Vec3& pov);
Vec3 fromYUpPoint(const Vec3& yUp);
/// R_y = S R_p S; as a quaternion (w, -x, -y, z).
Mat3 toYUpRotation(const Mat3& pov);
Quat toYUpQuat(const Quat& pov);
Quat fromYUpQuat(const Quat& yUp);

/// A Blender camera with rotation_mode 'XYZ' and rotation_euler (a, b, c) in degrees
/// (R_b = Rz(c) Ry(b) Rx(a)) is, in POV-Ray's frame, intrinsic YZX [-c, -b, 90 - a]:
/// M Rz(c) M = Ry(-c), M Ry(b) M = Rz(-b), M Rx(a) M = Rx(-a), and M S = Rx(90). The map is
/// affine in the angles, so Blender's per-channel LINEAR Euler interpolation is flypath's
/// `orientation: euler` in this order.
EulerSequence blenderEulerXYZOrder();  ///< YZX, intrinsic
EulerAngles fromBlenderEulerXYZ(const EulerAngles& blenderDegrees);

/// Blender's default sensor width (mm), the one exported cameras use (path/lens.h's, whose
/// thin-lens model assumes it).
using flypath::kSensorWidthMm;

/// With sensor_fit HORIZONTAL: lens = sensor_width / (2 tan(fov / 2)), fov in degrees
/// (horizontal, POV-Ray's `angle`), lens and sensor in mm.
double lensFromFov(double fovDegrees, double sensorWidthMm = kSensorWidthMm);
double fovFromLens(double lensMm, double sensorWidthMm = kSensorWidthMm);
/// The vertical field of view (degrees) of a width x height picture whose
/// horizontal one is `fovDegrees`, pixels square: 2 atan(tan(fov / 2) h / w).
double verticalFov(double fovDegrees, int width, int height);
double horizontalFov(double verticalFovDegrees, int width, int height);

/// Blender's shortest lens (mm): a shorter one is clamped to it, silently.
inline constexpr double kMinBlenderLensMm = 1.0;
/// The widest horizontal field of view Blender can show on flypath's 36 mm sensor:
/// fovFromLens(kMinBlenderLensMm), about 173.6 degrees.
double maxBlenderFov();
/// Throws Error(BadInput), naming the frame, when `pose`'s field of view is wider than
/// maxBlenderFov(): Blender would clamp the lens and render a narrower picture than asked.
void requireBlenderFov(const Pose& pose);

/// One frame's camera in Blender's frame.
/// A camera's depth of field in Blender: `dof.focus_distance` and `dof.aperture_fstop`.
/// Blender takes the lens's millimetres as thousandths of a scene unit whatever the
/// scene's unit scale, so its aperture is lens * 1e-3 / fstop units: flypath's f-number
/// times metres_per_unit gives the aperture of path/lens.h's model.
struct BlenderDof {
    double focusDistance = 10.0;  ///< scene units along the view axis
    double fStop = 2.8;           ///< Blender's aperture_fstop
    int samples = 64;             ///< the least render samples (path/lens.h: dof_samples)
};

/// One key of a motion-blurred frame's camera (Pose::subframes): Blender keys the camera
/// at frame + `offset` while the shutter is open.
struct BlenderSubframe {
    double offset = 0.0;  ///< Blender frames from the frame's own time: (t_i - t) fps
    Vec3 location{0.0};
    Quat rotation = identityQuat();  ///< on the same hemisphere as the key before it
    double lens = 50.0;
};

/// Blender's own motion blur for a blurred frame: `render.motion_blur_shutter` (in
/// frames, as flypath's `shutter` is a fraction of the frame interval) centred on the
/// frame, and the camera's keys at the sub-frame times.
struct BlenderMotionBlur {
    double shutter = 0.0;  ///< frames the shutter is open (ShutterSettings::open)
    std::vector<BlenderSubframe> keys;
};

struct BlenderPose {
    int frame = 0;  ///< flypath's frame number (Blender's is frame + offset)
    Vec3 location{0.0};
    Quat rotation = identityQuat();         ///< rotation_quaternion [w, x, y, z]
    double lens = 50.0;                     ///< mm, with sensor_fit HORIZONTAL and kSensorWidthMm
    std::optional<BlenderDof> dof;          ///< set when the pose has a lens
    std::optional<BlenderMotionBlur> blur;  ///< set when the pose has sub-frames
};
/// The frame's camera. With the path's `fps` (above 0) and `shutter`, a pose with sub-frames
/// also gets `blur`; without them (a camera a frame: export, emit's camera.py) none.
BlenderPose toBlenderPose(const Pose& pose, double fps = 0.0, const ShutterSettings& shutter = {});
/// Back to POV-Ray's frame (time is left 0: Blender frames carry none).
Pose fromBlenderPose(const BlenderPose& pose);

}  // namespace flypath::blender
