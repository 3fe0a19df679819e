#pragma once
/// Orientation tracks: keyed quaternions interpolated over time.
///
/// A track is built once from its keys (hemisphere alignment and control
/// points are precomputed); sampling is then a binary search for the segment
/// plus a few slerps.

#include <memory>
#include <vector>

#include "rotation/euler.h"
#include "rotation/orientation_mode.h"
#include "rotation/quaternion.h"

namespace flypath {

/// Open: the first and last keys are ends (SQUAD's s = q there, the spline's end rates).
/// Closed: the track loops; the last key is the same pose as the first and both are
/// treated as one interior key between the second-last and the second key (with their
/// intervals), so the seam has the continuity of any other key.
enum class TrackEnds { Open, Closed };

/// Keys for a quaternion track. times strictly increasing, at least 2 keys.
struct OrientationKeys {
    std::vector<double> times;
    std::vector<Quat> rotations;
};

/// Keys for `OrientationMode::Euler`: angle triples in one sequence, used
/// exactly as given (350 -> 10 sweeps 340 degrees).
struct EulerKeys {
    EulerSequence sequence;
    std::vector<double> times;
    std::vector<EulerAngles> angles;
};

class OrientationTrack {
  public:
    virtual ~OrientationTrack() = default;

    /// Orientation at time t (clamped to the key range).
    virtual Quat at(double t) const = 0;

    /// Which samples a finite difference uses at time t.
    enum class Side {
        Central,  ///< t - h and t + h (one-sided at the ends of the track)
        Before,   ///< t - 2h .. t: the limit from the segment ending at t
        After,    ///< t .. t + 2h: the limit from the segment starting at t
    };

    /// World-frame angular velocity in rad/s: omega with dq/dt = 1/2 omega q.
    /// Second-order finite difference of log(q(t + s) q(t)^-1), with h = 1e-5 of the
    /// segment's duration (accurate to ~1e-9 relative for these smooth curves).
    Vec3 angularVelocity(double t, Side side = Side::Central) const;
    /// World-frame angular acceleration in rad/s^2: the finite difference of
    /// angularVelocity with h = 1e-3 of the segment's duration.
    Vec3 angularAcceleration(double t, Side side = Side::Central) const;

    double startTime() const { return times_.front(); }
    double endTime() const { return times_.back(); }
    const std::vector<double>& keyTimes() const { return times_; }

    /// Index i of the segment [t_i, t_{i+1}] that contains t (clamped).
    std::size_t segmentAt(double t) const;

  protected:
    explicit OrientationTrack(std::vector<double> times) : times_(std::move(times)) {}
    std::vector<double> times_;
};

/// Builds a quaternion track for Squad, SquadTimed (squad_control_points.h), Spline
/// (rotation_spline.h), Tcb (all parameters 0; see makeTcbTrack for others), Slerp or Nlerp. Keys
/// are made hemisphere-consistent first, so the curve does not depend on the signs given.
/// SquadTimed: SQUAD with separate incoming and outgoing control points per key,
/// placed so that the angular velocity at each key is the same from both sides
/// (see squad_control_points.h and docs/interpolation.md for the construction).
/// Throws std::invalid_argument for other modes or bad keys.
std::unique_ptr<OrientationTrack> makeOrientationTrack(OrientationMode mode,
                                                       const OrientationKeys& keys,
                                                       TrackEnds ends = TrackEnds::Open);
/// Builds the per-channel Euler track.
std::unique_ptr<OrientationTrack> makeEulerTrack(const EulerKeys& keys);

/// Keys negated where needed so that dot(q[i-1], q[i]) >= 0.
std::vector<Quat> alignHemispheres(std::vector<Quat> rotations);

/// SQUAD inner control points with uniform key spacing (Shoemake):
/// s_i = exp(-(log(q[i+1] q[i]^-1) + log(q[i-1] q[i]^-1)) / 4) q[i],
/// s_0 = q_0, s_{n-1} = q_{n-1}. Input must already be hemisphere-aligned.
std::vector<Quat> squadControlPoints(const std::vector<Quat>& aligned);

}  // namespace flypath
