#pragma once
/// `spline`: the port of scipy's RotationSpline (scipy/spatial/transform/_rotation_spline.py,
/// 1.10), and whether it has a solution for given keys.

#include <memory>

#include "rotation/orientation_track.h"

namespace flypath {

/// scipy's RotationSpline (`spline`): cubic in the rotation vector per segment, angular
/// rate and acceleration continuous at keys, end rates the first and last segments' mean
/// rates; agrees with scipy 1.10 to rounding (tests/data/spline-scipy.csv).
/// Closed: the same equations at the seam as at every interior key (a periodic system; not
/// one scipy offers).
std::unique_ptr<OrientationTrack> makeSplineTrack(const OrientationKeys& keys,
                                                  TrackEnds ends = TrackEnds::Open);
/// Whether that spline exists: the iteration for its angular rates can diverge (keys close
/// in time with large turns between them beside long segments), and its rates then
/// overflow to inf and NaN. scipy's RotationSpline fails on such keys too ("Found zero norm
/// quaternions"). The path checks refuse the mode for them.
bool splineSolvable(const OrientationKeys& keys, TrackEnds ends = TrackEnds::Open);

}  // namespace flypath
