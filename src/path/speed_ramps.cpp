#include "path/speed_ramps.h"

#include <algorithm>
#include <cmath>

namespace flypath {

namespace {

/// The distance a smoothstep ramp from rest has covered at fraction x of it, in units
/// of v_c times the ramp's length: the integral of 3x^2 - 2x^3, x^3 - x^4 / 2.
double rampDistance(double x) {
    return x * x * x * (1.0 - 0.5 * x);
}

double rampSpeed(double x) {
    return x * x * (3.0 - 2.0 * x);
}

/// The x in [0, 1] with rampDistance(x) = d, d in [0, 1/2]: bisection (the function is
/// monotone, and flat at 0, where Newton steps would crawl).
double rampFraction(double d) {
    double lo = 0.0;
    double hi = 1.0;
    for (int i = 0; i < 60; ++i) {
        const double mid = 0.5 * (lo + hi);
        (rampDistance(mid) < d ? lo : hi) = mid;
    }
    return 0.5 * (lo + hi);
}

}  // namespace

double cruiseSpeed(double length, double duration, const SpeedRamps& ramps) {
    return length / (duration - 0.5 * (ramps.accelerate + ramps.decelerate));
}

SpeedProfile::SpeedProfile(double t0, double t1, double length, const SpeedRamps& ramps)
    : t0_(t0),
      t1_(t1),
      length_(length),
      accelerate_(ramps.accelerate),
      decelerate_(ramps.decelerate),
      cruise_(ramped() ? flypath::cruiseSpeed(length, t1 - t0, ramps) : length / (t1 - t0)) {}

double SpeedProfile::distanceAt(double t) const {
    t = std::clamp(t, t0_, t1_);
    if (!ramped())
        return length_ * (t - t0_) / (t1_ - t0_);
    const double since = t - t0_;
    const double until = t1_ - t;
    if (since < accelerate_)
        return cruise_ * accelerate_ * rampDistance(since / accelerate_);
    if (until < decelerate_)
        return length_ - cruise_ * decelerate_ * rampDistance(until / decelerate_);
    return std::min(length_, cruise_ * (0.5 * accelerate_ + (since - accelerate_)));
}

double SpeedProfile::speedAt(double t) const {
    t = std::clamp(t, t0_, t1_);
    if (!ramped())
        return length_ / (t1_ - t0_);
    const double since = t - t0_;
    const double until = t1_ - t;
    if (since < accelerate_)
        return cruise_ * rampSpeed(since / accelerate_);
    if (until < decelerate_)
        return cruise_ * rampSpeed(until / decelerate_);
    return cruise_;
}

double SpeedProfile::timeAtDistance(double s) const {
    if (!ramped())
        return t0_ + (t1_ - t0_) * s / length_;
    if (!(s > 0.0))
        return t0_;
    if (!(s < length_))
        return t1_;
    const double up = 0.5 * cruise_ * accelerate_;  // covered by the end of the first ramp
    const double down = 0.5 * cruise_ * decelerate_;
    if (s < up)
        return t0_ + accelerate_ * rampFraction(s / (cruise_ * accelerate_));
    if (s > length_ - down)
        return t1_ - decelerate_ * rampFraction((length_ - s) / (cruise_ * decelerate_));
    return std::min(t1_, t0_ + accelerate_ + (s - up) / cruise_);
}

}  // namespace flypath
