#pragma once
/// Sampling a validated path into per-frame poses.

#include <memory>
#include <vector>

#include "path/camera_path.h"

namespace flypath {

/// N = floor((t_last - t0) * fps + 1e-9) + 1.
int frameCount(const CameraPath& path);
/// t0 + i / fps.
double frameTime(const CameraPath& path, int frame);

/// Interpolates one path under one orientation mode. Built once (tracks,
/// control points, arc-length tables); each query is then cheap.
class PathSampler {
public:
    PathSampler(const CameraPath& path, OrientationMode mode);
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
    /// camera at `time`, including any speed reparameterization.
    Vec3 angularVelocity(double time) const;
    Vec3 angularAcceleration(double time) const;

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

/// The pose of every frame 0 .. N-1, orientation interpolated with `mode`.
std::vector<Pose> sampleTrack(const CameraPath& path, OrientationMode mode);

}  // namespace flypath
