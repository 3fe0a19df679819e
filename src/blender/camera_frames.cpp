#include "blender/camera_frames.h"

#include <cmath>
#include <sstream>

#include "core/check.h"
#include "core/error.h"

namespace flypath::blender {
namespace {

constexpr double kHalfSqrt2 = 0.70710678118654752440;  // sqrt(1/2)

// M: swaps y and z. S: negates z. Columns are glm's first index.
Mat3 swapYZ() {
    return Mat3(1, 0, 0, 0, 0, 1, 0, 1, 0);
}
Mat3 flipZ() {
    return Mat3(1, 0, 0, 0, 1, 0, 0, 0, -1);
}

// The Blender quaternion map is its own inverse (apply it twice: each
// component comes back), so one function serves both ways.
Quat swapFrameQuat(const Quat& q) {
    return Quat(kHalfSqrt2 * (q.w + q.x), kHalfSqrt2 * (q.w - q.x), -kHalfSqrt2 * (q.y + q.z),
                kHalfSqrt2 * (q.z - q.y));
}

}  // namespace

Vec3 toBlenderPoint(const Vec3& pov) {
    return Vec3(pov.x, pov.z, pov.y);
}
Vec3 fromBlenderPoint(const Vec3& blender) {
    return Vec3(blender.x, blender.z, blender.y);
}

Mat3 toBlenderRotation(const Mat3& pov) {
    return swapYZ() * pov * flipZ();
}
Mat3 fromBlenderRotation(const Mat3& blender) {
    return swapYZ() * blender * flipZ();
}

Quat toBlenderQuat(const Quat& pov) {
    return swapFrameQuat(pov);
}
Quat fromBlenderQuat(const Quat& blender) {
    return swapFrameQuat(blender);
}

Vec3 toYUpPoint(const Vec3& pov) {
    return Vec3(pov.x, pov.y, -pov.z);
}
Vec3 fromYUpPoint(const Vec3& yUp) {
    return Vec3(yUp.x, yUp.y, -yUp.z);
}
Mat3 toYUpRotation(const Mat3& pov) {
    return flipZ() * pov * flipZ();
}
// Conjugating by the mirror S turns the rotation axis (ax, ay, az) into
// (ax, ay, -az) and reverses the angle: (w, v) -> (w, -S v).
Quat toYUpQuat(const Quat& pov) {
    return Quat(pov.w, -pov.x, -pov.y, pov.z);
}
Quat fromYUpQuat(const Quat& yUp) {
    return Quat(yUp.w, -yUp.x, -yUp.y, yUp.z);
}

EulerSequence blenderEulerXYZOrder() {
    return EulerSequence{{1, 2, 0}, true};
}
EulerAngles fromBlenderEulerXYZ(const EulerAngles& blenderDegrees) {
    return EulerAngles(-blenderDegrees.z, -blenderDegrees.y, 90.0 - blenderDegrees.x);
}

double lensFromFov(double fovDegrees, double sensorWidthMm) {
    return sensorWidthMm / (2.0 * std::tan(radians(fovDegrees) / 2.0));
}
double fovFromLens(double lensMm, double sensorWidthMm) {
    return degrees(2.0 * std::atan(sensorWidthMm / (2.0 * lensMm)));
}

double maxBlenderFov() {
    return fovFromLens(kMinBlenderLensMm);
}

void requireBlenderFov(const Pose& pose) {
    if (pose.fov <= maxBlenderFov())
        return;
    std::ostringstream message;
    message.precision(6);
    message << "frame " << pose.frame << " has a field of view of " << pose.fov
            << " degrees, which needs a lens of " << lensFromFov(pose.fov)
            << " mm on flypath's 36 mm sensor, below Blender's " << kMinBlenderLensMm
            << " mm minimum (at most " << maxBlenderFov()
            << " degrees): Blender would clamp the lens and render a narrower view; "
               "POV-Ray renders it";
    throw Error(ExitCode::BadInput, message.str());
}
double verticalFov(double fovDegrees, int width, int height) {
    return degrees(2.0 * std::atan(std::tan(radians(fovDegrees) / 2.0) * height / width));
}
double horizontalFov(double verticalFovDegrees, int width, int height) {
    return degrees(2.0 * std::atan(std::tan(radians(verticalFovDegrees) / 2.0) * width / height));
}

BlenderPose toBlenderPose(const Pose& pose, double fps, const ShutterSettings& shutter) {
    BlenderPose b;
    b.frame = pose.frame;
    b.location = toBlenderPoint(pose.position);
    b.rotation = toBlenderQuat(pose.orientation);
    b.lens = lensFromFov(pose.fov);
    if (pose.lens)
        b.dof = BlenderDof{pose.lens->focusDistance, b.lens * 1e-3 / pose.lens->aperture,
                           pose.lens->samples};
    if (pose.subframes.empty() || fps <= 0.0)
        return b;
    FLYPATH_CHECK(shutter.active(), "toBlenderPose: a blurred frame without the path's shutter");
    BlenderMotionBlur blur;
    blur.shutter = shutter.open;
    // Blender interpolates the four components apart: consecutive keys on one hemisphere,
    // the first on the frame's own, so that the short way between keys is the one it takes.
    Quat previous = b.rotation;
    for (const Pose& sub : pose.subframes) {
        BlenderSubframe key;
        key.offset = (sub.time - pose.time) * fps;
        key.location = toBlenderPoint(sub.position);
        key.rotation = toBlenderQuat(sub.orientation);
        if (dot(key.rotation, previous) < 0.0)
            key.rotation = -key.rotation;
        previous = key.rotation;
        key.lens = lensFromFov(sub.fov);
        blur.keys.push_back(key);
    }
    b.blur = std::move(blur);
    return b;
}

Pose fromBlenderPose(const BlenderPose& pose) {
    Pose p;
    p.frame = pose.frame;
    p.position = fromBlenderPoint(pose.location);
    p.orientation = fromBlenderQuat(pose.rotation);
    p.fov = fovFromLens(pose.lens);
    return p;
}

}  // namespace flypath::blender
