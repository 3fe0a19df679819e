#pragma once
/// What easing and speed ramps (issue 23) change, as `flypath check` prints it under the
/// path's length: the eased keys and the peak speed with and without the easing, or the
/// ramps and the cruise speed v_c.

#include <iosfwd>

#include "path/camera_path.h"

namespace flypath {

/// The camera's peak linear speed (units/s) over the path: `samples` + 1 even samples a
/// segment, its two key ends included (one-sided, from inside the segment).
double peakLinearSpeed(const CameraPath& path, int samples = 64);

/// Lines for `check`'s summary, nothing when the path has neither `ease` nor ramps:
///   easing: key 1 (1), key 3 (in 0.2, out 0.6); peak speed 2.905 units/s (3.577 without)
///   speed ramps: accelerate 1.500 s, decelerate 2.000 s; cruise speed 3.120 units/s
void printTimingSummary(std::ostream& out, const CameraPath& path, double length);

}  // namespace flypath
