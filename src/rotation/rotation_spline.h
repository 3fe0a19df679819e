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
/// A key's angular rate above this many times the fastest segment's mean rate (|rotvec| / dt)
/// shows that the iteration for the rates has run away. Where it settles, the key rates stay
/// within 1.6 times that rate (2,000 random key sets of issue 22's kind, 3,000 harsh ones:
/// turns of 60-170 degrees, some in 0.03-0.1 s); where it runs away they end far beyond it
/// (24 to 1e139 times in tests/data/spline-scipy-solvability.csv, 1e170 rad/s on the files
/// known to diverge, where scipy then fails). 3 of those 3,000 harsh sets wander, unsettled,
/// between 3 and 10 times: kept, as scipy keeps them.
constexpr double kSplineExplodingRateFactor = 10.0;
/// Whether that spline exists, decided by what the iteration for its rates (scipy's, at most
/// 10 steps) came to: it has none when a coefficient is not finite or a key's rate explodes
/// (above kSplineExplodingRateFactor times the fastest mean rate). That happens on keys close
/// in time with large turns beside long segments, where scipy's RotationSpline fails too
/// ("Found zero norm quaternions") or returns such rates. An iteration that has not settled
/// in 10 steps but stays bounded is not a refusal: scipy returns its tenth iterate, and so
/// does makeSplineTrack (tests/data/spline-scipy-solvability.csv). The path checks refuse
/// the mode where there is no solution.
bool splineSolvable(const OrientationKeys& keys, TrackEnds ends = TrackEnds::Open);

}  // namespace flypath
