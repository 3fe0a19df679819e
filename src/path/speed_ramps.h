#pragma once
/// `speed: constant` with `accelerate` and `decelerate` (docs/interpolation.md, "Cruise
/// speed with smooth start and stop"): the distance covered along the path against wall
/// time. The speed rises from rest as smoothstep, v(t) = v_c (3x^2 - 2x^3) with x the
/// fraction of the ramp, holds v_c, and falls back to rest the same way, so
/// v_c = L / (T - (accelerate + decelerate) / 2).

#include "path/camera_path.h"

namespace flypath {

class SpeedProfile {
  public:
    /// From t0 to t1 over `length`; ramps.accelerate + ramps.decelerate <= t1 - t0.
    SpeedProfile(double t0, double t1, double length, const SpeedRamps& ramps);

    /// Distance covered at time t (clamped): L (t - t0) / T without ramps, bit for bit.
    double distanceAt(double t) const;
    /// Speed (units/s) at time t (clamped).
    double speedAt(double t) const;
    /// The time at which distance s is covered (clamped), the inverse of distanceAt.
    double timeAtDistance(double s) const;
    /// v_c: the speed between the ramps (L / T without them).
    double cruiseSpeed() const { return cruise_; }

  private:
    bool ramped() const { return accelerate_ > 0.0 || decelerate_ > 0.0; }

    double t0_;
    double t1_;
    double length_;
    double accelerate_;
    double decelerate_;
    double cruise_;
};

/// v_c = L / (T - (accelerate + decelerate) / 2), for `check`'s summary.
double cruiseSpeed(double length, double duration, const SpeedRamps& ramps);

}  // namespace flypath
