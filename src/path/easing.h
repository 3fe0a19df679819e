#pragma once
/// Easing at keys (docs/interpolation.md, "Easing at keys"): the time warp that brings
/// the camera to rest at a key with `ease`, applied to every interpolated quantity by
/// evaluating it at the warped time.

#include <cstddef>
#include <vector>

#include "path/camera_path.h"
#include "rotation/orientation_track.h"

namespace flypath {

/// The warp of one key segment: h(u) = (a + b - 2) u^3 + (3 - 2a - b) u^2 + a u, with
/// h(0) = 0, h(1) = 1, h'(0) = a = 1 - out_i, h'(1) = b = 1 - in_i+1. Monotone for a, b
/// in [0, 1].
struct EaseCubic {
    double a = 1.0;  ///< h'(0)
    double b = 1.0;  ///< h'(1)

    double value(double u) const { return ((cubic() * u + quadratic()) * u + a) * u; }
    /// h'(u)
    double slope(double u) const { return (3.0 * cubic() * u + 2.0 * quadratic()) * u + a; }
    /// h''(u)
    double curvature(double u) const { return 6.0 * cubic() * u + 2.0 * quadratic(); }
    bool identity() const { return a == 1.0 && b == 1.0; }

  private:
    double cubic() const { return a + b - 2.0; }
    double quadratic() const { return 3.0 - 2.0 * a - b; }
};

/// The warp of a whole path: wall time t in segment i maps to
/// t_i + h_i(u) (t_i+1 - t_i), u = (t - t_i) / (t_i+1 - t_i). The identity, bit for
/// bit, where no key is eased.
class KeyEasing {
  public:
    explicit KeyEasing(const CameraPath& path);

    /// Whether any key has a non-zero `ease`.
    bool any() const { return any_; }
    /// The warped time of wall time `t` (clamped to the keys' range).
    double warp(double t) const;
    /// d warp / dt at `t`; at a key, `side` picks the segment (Central: the one `t`
    /// starts, as OrientationTrack::segmentAt).
    double rate(double t, OrientationTrack::Side side = OrientationTrack::Side::Central) const;
    /// d^2 warp / dt^2 at `t`, the same way.
    double rateChange(double t,
                      OrientationTrack::Side side = OrientationTrack::Side::Central) const;

  private:
    std::size_t segmentAt(double t, OrientationTrack::Side side) const;

    std::vector<double> times_;
    std::vector<EaseCubic> segments_;
    bool any_ = false;
};

/// Whether some key of `path` has a non-zero `ease`.
bool hasEasing(const CameraPath& path);

}  // namespace flypath
