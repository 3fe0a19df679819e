#pragma once
/// Sampling a validated path into per-frame poses.

#include <cstddef>
#include <functional>
#include <memory>
#include <vector>

#include "path/camera_path.h"

namespace flypath {

/// N = floor((t_last - t0) * fps + 1e-9) + 1; for a closed path the frames before the
/// last key only, N = ceil((t_last - t0) * fps - 1e-9), so that the sequence loops
/// without showing the seam's pose twice.
int frameCount(const CameraPath& path);
/// The same N for a duration and a frame rate, in double so that nothing
/// overflows: what loaders compare against PathLimits::maxFrames before any
/// int holds it.
double frameCountFor(double duration, double fps);
/// Sets the path's frame rate (a command's `--fps`): throws Error(BadInput) when `fps`
/// is not a finite positive number or makes the path longer than PathLimits::maxFrames.
void setFrameRate(CameraPath& path, double fps);
/// t0 + i / fps.
double frameTime(const CameraPath& path, int frame);

/// Interpolates one path under one orientation mode. Built once (tracks,
/// control points, arc-length tables); each query is then cheap.
class PathSampler {
  public:
    PathSampler(const CameraPath& path, OrientationMode mode);
    /// `samePath`'s path under `mode`, sharing its copy of the path, its curves
    /// and its arc-length table (each as large as the path).
    PathSampler(const PathSampler& samePath, OrientationMode mode);
    ~PathSampler();
    PathSampler(PathSampler&&) noexcept;
    PathSampler& operator=(PathSampler&&) noexcept;

    const CameraPath& path() const;
    OrientationMode mode() const;
    int frameCount() const;

    /// The pose at frame i (time t0 + i / fps).
    Pose pose(int frame) const;
    /// The pose at any time in [t0, t_last] (clamped). With `speed: constant`
    /// the time is reparameterized by arc length first.
    Pose poseAt(double time) const;

    /// World-frame angular velocity (rad/s) and acceleration (rad/s^2) of the
    /// camera at `time`, including any speed reparameterization (chain rule on
    /// the track's finite-difference velocity; the acceleration is a central
    /// difference of that velocity, h = 1e-4 of the path's duration). `side` picks the
    /// one-sided limit at a key (the track's, see OrientationTrack::Side).
    Vec3 angularVelocity(double time,
                         OrientationTrack::Side side = OrientationTrack::Side::Central) const;
    Vec3 angularAcceleration(double time,
                             OrientationTrack::Side side = OrientationTrack::Side::Central) const;

    /// Velocity of the camera's position (units/s) at `time`, including easing and any
    /// speed reparameterization; `side` picks the one-sided limit at a key.
    Vec3 velocity(double time, OrientationTrack::Side side = OrientationTrack::Side::Central) const;

    /// The keyed time whose curve value is shown at `time`: the eased time for
    /// `speed: keyed` (the identity without `ease`), the arc-length reparameterization
    /// for `constant` (with its ramps).
    double curveTime(double time) const;
    /// The times at which each key is reached (its own time unless
    /// `speed: constant` moved it).
    std::vector<double> keyTimes() const;
    /// Under `follow`, the bank at `time` in degrees (positive: the camera's up tilted
    /// to its right); 0 under every other mode.
    double bankDegrees(double time) const;
    /// Length of the position curve, in scene units.
    double pathLength() const;
    /// Length of the position curve between key i and key i + 1.
    double segmentLength(std::size_t segment) const;

  private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

/// The pose of every frame 0 .. N-1, orientation interpolated with `mode`.
/// Quaternion signs are made deterministic and continuous: frame 0 has w >= 0
/// (when w == 0, its first non-zero component is positive) and every later
/// frame is in the same hemisphere as the one before (dot >= 0). PathSampler's
/// pose() leaves signs as the track gives them (the rotation is the same).
std::vector<Pose> sampleTrack(const CameraPath& path, OrientationMode mode);

/// Applies sampleTrack's sign convention to a sequence of poses.
void alignOutputSigns(std::vector<Pose>& poses);

/// sampleTrack's poses one at a time, in frame order, to `each`: memory does
/// not grow with the number of frames (`flypath sample` streams its rows).
void forEachSample(const CameraPath& path, OrientationMode mode,
                   const std::function<void(const Pose&)>& each);

}  // namespace flypath
