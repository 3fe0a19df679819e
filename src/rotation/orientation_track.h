#pragma once
/// Orientation tracks: keyed quaternions interpolated over time.
///
/// A track is built once from its keys (hemisphere alignment and control
/// points are precomputed); sampling is then a binary search for the segment
/// plus a few slerps.

#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "core/enum_names.h"
#include "rotation/euler.h"
#include "rotation/kochanek_bartels.h"
#include "rotation/quaternion.h"

namespace flypath {

/// The orientation interpolation modes a path can use. LookAt is not a
/// quaternion track: the path stage aims the camera at interpolated targets.
enum class OrientationMode { Squad, SquadTimed, Spline, Tcb, Slerp, Nlerp, Euler, LookAt };

/// "squad", "squad-timed", "spline", "tcb", "slerp", "nlerp", "euler", "look-at", in this
/// order.
const EnumNames<OrientationMode>& orientationModeNames();
std::string_view toString(OrientationMode mode);
bool parseOrientationMode(std::string_view name, OrientationMode& mode);
/// Every mode, in the order of orientationModeNames().
const std::vector<OrientationMode>& allOrientationModes();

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

/// Builds a quaternion track for Squad, SquadTimed, Spline, Tcb (all parameters 0; see
/// makeTcbTrack for others), Slerp or Nlerp. Keys are made
/// hemisphere-consistent first, so the curve does not depend on the signs given.
/// SquadTimed: SQUAD with separate incoming and outgoing control points per key,
/// placed so that the angular velocity at each key is the same from both sides
/// (see orientation_track.cpp and docs/interpolation.md for the construction).
/// Throws std::invalid_argument for other modes or bad keys.
std::unique_ptr<OrientationTrack> makeOrientationTrack(OrientationMode mode,
                                                       const OrientationKeys& keys,
                                                       TrackEnds ends = TrackEnds::Open);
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
/// Builds the per-channel Euler track.
std::unique_ptr<OrientationTrack> makeEulerTrack(const EulerKeys& keys);

/// Keys negated where needed so that dot(q[i-1], q[i]) >= 0.
std::vector<Quat> alignHemispheres(std::vector<Quat> rotations);

/// SQUAD inner control points with uniform key spacing (Shoemake):
/// s_i = exp(-(log(q[i+1] q[i]^-1) + log(q[i-1] q[i]^-1)) / 4) q[i],
/// s_0 = q_0, s_{n-1} = q_{n-1}. Input must already be hemisphere-aligned.
std::vector<Quat> squadControlPoints(const std::vector<Quat>& aligned);

/// squad-timed's control points. At an interior key i with neighbouring intervals
/// d0 = t_i - t_{i-1} and d1 = t_{i+1} - t_i, the target angular velocity is the
/// non-uniform (Bessel / Catmull-Rom) weighting of the neighbouring chords
///   w_i = (d1 D0 / d0 + d0 D1 / d1) / (d0 + d1),  D0 = 2 log(q_i q_{i-1}^-1), D1 = ...
/// The SQUAD derivative at a key is exact: dq/dh q^-1 = L + 2 log(s q^-1) on the outgoing
/// side, with L = log(q_{i+1} q_i^-1). Writing s = exp(X) q, log(s q^-1) = X only while
/// |X| < pi (the principal range), so the outgoing and incoming control points
///   s_i+ = exp(X+) q_i,  X+ = (alpha w_i d1 / 2 - L1) / 2,
///   s_i- = exp(X-) q_i,  X- = (-alpha w_i d0 / 2 - L0) / 2,
/// give the angular velocity alpha w_i from both sides as long as |X+-| <= the limit
/// below. alpha is 1 (the target) wherever that holds; otherwise (very uneven intervals
/// around a large turn) it is the largest alpha in [0, 1] that keeps both control points
/// within the limit: the key keeps the target's direction, slower, and the same from both
/// sides (still C1, never reversed). alpha = 0 always qualifies, since |L| <= pi/2 for
/// hemisphere-aligned keys. For equal intervals and alpha = 1 both points reduce to
/// Shoemake's s_i. References: Shoemake, "Animating rotation with quaternion curves",
/// SIGGRAPH 1985; Kim, Kim & Shin, "A general construction scheme for unit quaternion
/// curves with simple high order derivatives", SIGGRAPH 1995.
struct TimedControlPoints {
    std::vector<Quat> outgoing;  ///< s_i+, the start of segment i's control arc
    std::vector<Quat> incoming;  ///< s_i-, the end of segment i-1's control arc
    std::vector<Vec3> target;    ///< w_i in rad/s, leaving key i (zero at the end keys)
    std::vector<Vec3> achieved;  ///< alpha w_i: the angular velocity leaving key i
    std::vector<double> scale;   ///< alpha_i (1 where the target is met)
};
/// |X| limit for squad-timed's control rotations: 0.9 pi, a 10% margin below the
/// principal-range edge where log(s q^-1) turns the tangent round.
constexpr double kSquadTimedControlLimit = 0.9 * kPi;
/// From hemisphere-aligned unit keys.
TimedControlPoints squadTimedControlPoints(const std::vector<double>& times,
                                           const std::vector<Quat>& aligned,
                                           TrackEnds ends = TrackEnds::Open);
/// From any keys (normalized and aligned first, as makeOrientationTrack does); the
/// path checks use `achieved != target` to warn about the fallback.
TimedControlPoints squadTimedControlPoints(const OrientationKeys& keys,
                                           TrackEnds ends = TrackEnds::Open);

/// `tcb` (Kochanek-Bartels for quaternions): SQUAD segments whose control points give
/// key i the leaving and arriving half angular velocities (log rates per second)
///   v+ = (w.outgoingFromPrevious D0 + w.outgoingFromNext D1) * 2 / (d0 + d1),
///   v- = (w.incomingFromPrevious D0 + w.incomingFromNext D1) * 2 / (d0 + d1),
/// D0 = log(q_i q_{i-1}^-1), D1 = log(q_{i+1} q_i^-1), w = kochanekBartelsWeights(key i):
/// Kochanek and Bartels' tangents with their adjustment for uneven intervals (each side's
/// tangent per unit h scaled by 2 d / (d0 + d1)). Placed as squad-timed's, with the same
/// limit and fallback. End keys: s = q, as squad. With t = c = b = 0 and even spacing this
/// is exactly squad; with uneven spacing the key turns at 2 (D0 + D1) / (d0 + d1) from both
/// sides (the chord over the two intervals, as the catmull-rom position tangent is), which
/// is neither squad's (its rate jumps) nor squad-timed's Bessel weighting. Continuity != 0
/// makes the two sides differ (no longer C1), by design.
TimedControlPoints tcbControlPoints(const std::vector<double>& times,
                                    const std::vector<Quat>& aligned,
                                    const std::vector<TcbParameters>& tcb,
                                    TrackEnds ends = TrackEnds::Open);
/// `tcb` holds one entry per key, or is empty (all 0).
/// Closed: the seam takes the first key's parameters.
TimedControlPoints tcbControlPoints(const OrientationKeys& keys,
                                    const std::vector<TcbParameters>& tcb,
                                    TrackEnds ends = TrackEnds::Open);
std::unique_ptr<OrientationTrack> makeTcbTrack(const OrientationKeys& keys,
                                               const std::vector<TcbParameters>& tcb,
                                               TrackEnds ends = TrackEnds::Open);

/// squad(q0, q1, s0, s1, h) = slerp(slerp(q0, q1, h), slerp(s0, s1, h), 2h(1-h)).
Quat squad(const Quat& q0, const Quat& q1, const Quat& s0, const Quat& s1, double h);

}  // namespace flypath
