#pragma once
/// Inside rotation/ only: what the track files share. The segment lookup of piecewise
/// tracks, the checks and hemisphere alignment of keys, the great-circle arc, and the
/// tracks that squad, squad-timed and tcb (SQUAD segments) and slerp and nlerp build.

#include <algorithm>
#include <memory>
#include <vector>

#include "rotation/orientation_track.h"

namespace flypath {

inline Vec3 vectorPart(const Quat& q) {
    return Vec3(q.x, q.y, q.z);
}
inline Quat pure(const Vec3& v) {
    return Quat(0.0, v.x, v.y, v.z);
}

/// Throws std::invalid_argument unless there are 2 or more strictly increasing times, one
/// per key value.
void validateKeys(const std::vector<double>& times, std::size_t count);
/// Unit keys, hemisphere-aligned.
std::vector<Quat> alignedKeys(const std::vector<Quat>& rotations);

/// Piecewise tracks share the segment lookup; each segment maps (i, h) to a rotation.
/// Derived::evaluate is resolved statically (CRTP), so a sample costs one virtual call.
template <class Derived>
class SegmentTrack : public OrientationTrack {
  public:
    Quat at(double t) const final {
        const std::size_t i = segmentAt(t);
        const double h = std::clamp((t - times_[i]) * inverseDurations_[i], 0.0, 1.0);
        return static_cast<const Derived*>(this)->evaluate(i, h);
    }

  protected:
    explicit SegmentTrack(std::vector<double> times) : OrientationTrack(std::move(times)) {
        for (std::size_t i = 0; i + 1 < times_.size(); ++i) {
            inverseDurations_.push_back(1.0 / (times_[i + 1] - times_[i]));
        }
    }

  private:
    std::vector<double> inverseDurations_;
};

/// A great-circle arc with its angle precomputed, so each evaluation costs one sincos:
/// sin((1-h) theta) = sin(theta) cos(h theta) - cos(theta) sin(h theta).
struct Arc {
    Quat from, to;
    double theta = 0.0;
    double cosTheta = 1.0;
    double inverseSin = 0.0;  ///< 0 marks an arc too short for the sin-ratio formula

    Arc() = default;
    Arc(const Quat& a, const Quat& b);
    /// Same as slerpNoFlip(from, to, h), to rounding.
    Quat at(double h) const;
};

/// slerp (or nlerp) between consecutive hemisphere-aligned keys.
std::unique_ptr<OrientationTrack> makeSlerpTrack(std::vector<double> times,
                                                 std::vector<Quat> aligned, bool normalizedLinear);
/// SQUAD segments: key arc q_i -> q_{i+1} and control arc outgoing_i -> incoming_{i+1},
/// blended with weight 2h(1-h).
std::unique_ptr<OrientationTrack> makeSquadTrack(std::vector<double> times,
                                                 const std::vector<Quat>& aligned,
                                                 const std::vector<Quat>& outgoing,
                                                 const std::vector<Quat>& incoming);

}  // namespace flypath
