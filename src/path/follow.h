#pragma once
/// `orientation: follow`: the camera looks along its direction of travel (or at the
/// curve's point `look_ahead` seconds ahead), keeps the interpolated `up` (+y unless keys
/// give one), banks into turns by atan(F a_lat / 9.81) and adds the keys' `roll`.
/// docs/interpolation.md, "follow", gives the definitions.

#include <functional>
#include <vector>

#include "core/error.h"
#include "path/camera_path.h"
#include "path/position_curve.h"

namespace flypath {

/// `q` rolled about its viewing axis by `rollDegrees`: positive turns the camera's up
/// towards its right (the picture's horizon turns counter-clockwise).
Quat applyRoll(const Quat& q, double rollDegrees);

/// The follow orientation as a track over path time, the time a frame shows (not the
/// curve time: look_ahead and the lateral acceleration are in seconds as the camera
/// flies, whatever `speed:` does to the curve's pace).
class FollowTrack final : public OrientationTrack {
  public:
    /// `keyTimes`: when the camera reaches each key; `curveTime`: path time to the curve
    /// time shown then (monotone; the identity under `speed: keyed`). Throws
    /// Error(BadInput) when the camera never moves (nothing to follow).
    FollowTrack(const CameraPath& path, const PathCurves& curves, std::vector<double> keyTimes,
                std::function<double(double)> curveTime);

    Quat at(double t) const override;
    /// The bank at path time t in degrees (positive: up tilted to the camera's right,
    /// the inside of a right turn), within +-max_bank.
    double bankDegrees(double t) const;
    /// The unit direction of travel at curve time u; where the camera stands still, the
    /// last direction it moved in (the first one, before it ever moved).
    Vec3 travelDirection(double u) const;
    /// Whether the camera moves at curve time u (its speed above the path's threshold).
    bool movesAt(double u) const;

  private:
    Vec3 positionAt(double t) const;
    Vec3 aim(double t) const;
    Vec3 heldDirection(double u) const;
    Vec3 probeDirection(double from, double sign) const;
    std::size_t curveSegmentAt(double u) const;
    /// The camera's level right (before bank and roll) for a forward and an up.
    static Vec3 levelRight(const Vec3& forward, const Vec3& up);

    const PathCurves& curves_;
    std::function<double(double)> curveTime_;
    FollowSettings settings_;
    bool closed_ = false;
    double stillSpeed_ = 0.0;       ///< at most this (curve units / s) counts as still
    std::vector<bool> stationary_;  ///< per key segment: the camera stays at one point
};

/// Under `follow`: an error when the camera never moves, a warning at each key where it
/// stops (the direction there is held). Under every other mode: an error at each key
/// without an orientation (a follow path's key).
void checkFollow(const CameraPath& path, OrientationMode mode, std::vector<Diagnostic>& out);

}  // namespace flypath
