#pragma once
/// Motion reports for a camera path: one PathSampler per orientation mode.

#include <vector>

#include "path/camera_path.h"
#include "path/sampling.h"
#include "report/motion_report.h"

namespace flypath {

/// A report source reading a sampler (which must outlive it): orientation
/// from poseAt, velocity and acceleration from the sampler, so that
/// `speed: constant` reparameterization is included.
MotionSource motionSource(const PathSampler& sampler);

/// The report of `path` under each of `modes` (modes[0] the reference), at
/// every frame time, with the path's key times marked.
MotionReport measurePathMotion(const CameraPath& path, const std::vector<OrientationMode>& modes);

}  // namespace flypath
