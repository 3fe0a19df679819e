#pragma once
/// SQUAD control points that take key times into account: squad-timed's (Bessel-weighted
/// rates, the same from both sides of a key) and tcb's (Kochanek-Bartels), both placed
/// within a limit with one fallback; and squad's own at the seam of a closed track.

#include <memory>
#include <vector>

#include "rotation/kochanek_bartels.h"
#include "rotation/orientation_track.h"

namespace flypath {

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

/// squadControlPoints (Shoemake's), and on a closed track the seam's two keys placed as an
/// interior key between the second-last and the second key. Input hemisphere-aligned.
std::vector<Quat> squadControlPoints(const std::vector<double>& times,
                                     const std::vector<Quat>& aligned, TrackEnds ends);

}  // namespace flypath
