#include "rotation/orientation_track.h"

#include <algorithm>
#include <array>
#include <stdexcept>

#include "rotation/trig.h"

namespace flypath {

namespace {

Vec3 vectorPart(const Quat& q) {
    return Vec3(q.x, q.y, q.z);
}
Quat pure(const Vec3& v) {
    return Quat(0.0, v.x, v.y, v.z);
}

/// The rotation vector that takes `from` to `to` in world terms: 2 log(to from^-1).
Vec3 worldDelta(const Quat& from, const Quat& to) {
    Quat r = to * conjugate(from);
    if (r.w < 0.0)
        r = -r;
    return 2.0 * vectorPart(log(r));
}

void validateKeys(const std::vector<double>& times, std::size_t count) {
    if (times.size() < 2)
        throw std::invalid_argument("an orientation track needs 2 or more keys");
    if (times.size() != count)
        throw std::invalid_argument("key times and values differ in count");
    for (std::size_t i = 1; i < times.size(); ++i) {
        if (!(times[i] > times[i - 1])) {
            throw std::invalid_argument("key times must be strictly increasing");
        }
    }
}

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

class SlerpTrack final : public SegmentTrack<SlerpTrack> {
  public:
    SlerpTrack(std::vector<double> times, std::vector<Quat> keys, bool normalizedLinear)
        : SegmentTrack(std::move(times)), keys_(std::move(keys)), nlerp_(normalizedLinear) {}

    Quat evaluate(std::size_t i, double h) const {
        return nlerp_ ? nlerp(keys_[i], keys_[i + 1], h) : slerp(keys_[i], keys_[i + 1], h);
    }

  private:
    std::vector<Quat> keys_;
    bool nlerp_;
};

Quat weighted(const Quat& a, double wa, const Quat& b, double wb) {
    return Quat(wa * a.w + wb * b.w, wa * a.x + wb * b.x, wa * a.y + wb * b.y, wa * a.z + wb * b.z);
}

/// A great-circle arc with its angle precomputed, so each evaluation costs one sincos:
/// sin((1-h) theta) = sin(theta) cos(h theta) - cos(theta) sin(h theta).
struct Arc {
    Quat from, to;
    double theta = 0.0;
    double cosTheta = 1.0;
    double inverseSin = 0.0;  ///< 0 marks an arc too short for the sin-ratio formula

    Arc() = default;
    Arc(const Quat& a, const Quat& b) : from(a), to(b) {
        theta = arcAngle(a, b);
        cosTheta = std::cos(theta);
        inverseSin = theta > 1e-6 ? 1.0 / std::sin(theta) : 0.0;
    }

    /// Same as slerpNoFlip(from, to, h), to rounding.
    Quat at(double h) const {
        if (inverseSin == 0.0)
            return slerpNoFlip(from, to, h);
        const double s = std::sin(h * theta), c = std::cos(h * theta);
        return weighted(from, c - cosTheta * s * inverseSin, to, s * inverseSin);
    }
};

/// slerpNoFlip(a, b, u) for the outer SQUAD blend, where a and b change every sample.
/// acos(dot) is accurate enough here: the weights depend on the angle only to second
/// order when the angle is small. Unit inputs give a unit result to rounding, so there is
/// no normalization.
Quat blend(const Quat& a, const Quat& b, double u) {
    const double c = std::clamp(dot(a, b), -1.0, 1.0);
    if (c > 1.0 - 1e-12 || c < -1.0 + 1e-12)
        return slerpNoFlip(a, b, u);
    const double theta = arcCos(c);  // rotation/trig.h
    const double inverseSin = 1.0 / std::sqrt(1.0 - c * c);
    const double s = std::sin(u * theta), co = std::cos(u * theta);
    return weighted(a, co - c * s * inverseSin, b, s * inverseSin);
}

/// SQUAD segments: key arc q_i -> q_{i+1} and control arc a_i -> b_i, blended with
/// weight 2h(1-h). The inner slerps follow their arcs as given (Shoemake): the keys
/// are hemisphere-aligned, and the flip decision must not change inside a segment.
class SquadTrack final : public SegmentTrack<SquadTrack> {
  public:
    SquadTrack(std::vector<double> times, const std::vector<Quat>& keys,
               const std::vector<Quat>& outgoing, const std::vector<Quat>& incoming)
        : SegmentTrack(std::move(times)) {
        for (std::size_t i = 0; i + 1 < keys.size(); ++i) {
            keyArcs_.emplace_back(keys[i], keys[i + 1]);
            controlArcs_.emplace_back(outgoing[i], incoming[i + 1]);
        }
    }

    Quat evaluate(std::size_t i, double h) const {
        return blend(keyArcs_[i].at(h), controlArcs_[i].at(h), 2.0 * h * (1.0 - h));
    }

  private:
    std::vector<Arc> keyArcs_;
    std::vector<Arc> controlArcs_;
};

class EulerTrack final : public SegmentTrack<EulerTrack> {
  public:
    explicit EulerTrack(const EulerKeys& keys)
        : SegmentTrack(keys.times), sequence_(keys.sequence), angles_(keys.angles) {}

    Quat evaluate(std::size_t i, double h) const {
        return quatFromEuler(sequence_, lerpEuler(angles_[i], angles_[i + 1], h));
    }

  private:
    EulerSequence sequence_;
    std::vector<EulerAngles> angles_;
};

/// Time-aware control points ("squad-timed"). At an interior key i with neighbouring
/// intervals d0 = t_i - t_{i-1} and d1 = t_{i+1} - t_i, the target angular velocity is
/// the non-uniform (Catmull-Rom / Bessel) finite difference of the neighbouring deltas
///   w_i = (d1 * D0 / d0 + d0 * D1 / d1) / (d0 + d1),  D0 = 2 log(q_i q_{i-1}^-1), D1 = ...
/// The SQUAD derivative at a key is exact: dq/dh q^-1 = L + 2 log(s q^-1) on the
/// outgoing side, with L = log(q_{i+1} q_i^-1). Solving for separate outgoing and
/// incoming control points gives w_i on both sides, in time:
///   s_i+ = exp((w_i d1 / 2 - L1) / 2) q_i,  s_i- = exp((-w_i d0 / 2 - L0) / 2) q_i,
/// with L1 = log(q_{i+1} q_i^-1), L0 = log(q_{i-1} q_i^-1). For equal intervals both
/// reduce to Shoemake's s_i. References: Shoemake, "Animating rotation with quaternion
/// curves", SIGGRAPH 1985; Kim, Kim & Shin, "A general construction scheme for unit
/// quaternion curves with simple high order derivatives", SIGGRAPH 1995.
void timedControlPoints(const std::vector<double>& t, const std::vector<Quat>& q,
                        std::vector<Quat>& outgoing, std::vector<Quat>& incoming) {
    const std::size_t n = q.size();
    outgoing = q;
    incoming = q;
    for (std::size_t i = 1; i + 1 < n; ++i) {
        const double d0 = t[i] - t[i - 1];
        const double d1 = t[i + 1] - t[i];
        const Vec3 l0 = vectorPart(log(q[i - 1] * conjugate(q[i])));
        const Vec3 l1 = vectorPart(log(q[i + 1] * conjugate(q[i])));
        // Half angular velocity (log rate per second) at the key.
        const Vec3 v = (d1 * (-l0) / d0 + d0 * l1 / d1) / (d0 + d1);
        outgoing[i] = exp(pure((v * d1 - l1) / 2.0)) * q[i];
        incoming[i] = exp(pure((-v * d0 - l0) / 2.0)) * q[i];
    }
}

}  // namespace

const EnumNames<OrientationMode>& orientationModeNames() {
    static const EnumNames<OrientationMode> names{
        {OrientationMode::Squad, "squad"}, {OrientationMode::SquadTimed, "squad-timed"},
        {OrientationMode::Slerp, "slerp"}, {OrientationMode::Nlerp, "nlerp"},
        {OrientationMode::Euler, "euler"}, {OrientationMode::LookAt, "look-at"}};
    return names;
}

std::string_view toString(OrientationMode mode) {
    return orientationModeNames().nameOf(mode);
}

const std::vector<OrientationMode>& allOrientationModes() {
    static const std::vector<OrientationMode> modes = orientationModeNames().values();
    return modes;
}

bool parseOrientationMode(std::string_view name, OrientationMode& mode) {
    const std::optional<OrientationMode> parsed = orientationModeNames().parse(name);
    if (parsed)
        mode = *parsed;
    return parsed.has_value();
}

std::size_t OrientationTrack::segmentAt(double t) const {
    // upper_bound finds the first key after t; a t exactly on a key belongs to the
    // segment starting there (the last key belongs to the last segment).
    const auto it = std::upper_bound(times_.begin(), times_.end(), t);
    const std::size_t after = static_cast<std::size_t>(it - times_.begin());
    return std::clamp<std::size_t>(after == 0 ? 0 : after - 1, 0, times_.size() - 2);
}

Vec3 OrientationTrack::angularVelocity(double t, Side side) const {
    t = std::clamp(t, startTime(), endTime());
    const std::size_t seg =
        segmentAt(side == Side::Before && t > startTime() ? std::nextafter(t, startTime()) : t);
    const double h = 1e-5 * (times_[seg + 1] - times_[seg]);
    if (side == Side::Central && t - h >= startTime() && t + h <= endTime()) {
        return worldDelta(at(t - h), at(t + h)) / (2.0 * h);
    }
    const bool forward = side == Side::After || (side == Side::Central && t - h < startTime());
    const double s = forward ? h : -h;
    // Second-order one-sided difference: (4 f(s) - f(2s)) / (2s), with f(0) = 0.
    const Quat q0 = at(t);
    return (4.0 * worldDelta(q0, at(t + s)) - worldDelta(q0, at(t + 2.0 * s))) / (2.0 * s);
}

Vec3 OrientationTrack::angularAcceleration(double t, Side side) const {
    t = std::clamp(t, startTime(), endTime());
    const std::size_t seg =
        segmentAt(side == Side::Before && t > startTime() ? std::nextafter(t, startTime()) : t);
    const double h = 1e-3 * (times_[seg + 1] - times_[seg]);
    if (side == Side::Central && t - h >= startTime() && t + h <= endTime()) {
        return (angularVelocity(t + h) - angularVelocity(t - h)) / (2.0 * h);
    }
    const bool forward = side == Side::After || (side == Side::Central && t - h < startTime());
    const double s = forward ? h : -h;
    const Side inner = forward ? Side::After : Side::Before;
    const Vec3 w0 = angularVelocity(t, inner);
    return (4.0 * (angularVelocity(t + s, inner) - w0) -
            (angularVelocity(t + 2.0 * s, inner) - w0)) /
           (2.0 * s);
}

std::vector<Quat> alignHemispheres(std::vector<Quat> rotations) {
    for (std::size_t i = 1; i < rotations.size(); ++i) {
        if (dot(rotations[i - 1], rotations[i]) < 0.0)
            rotations[i] = -rotations[i];
    }
    return rotations;
}

std::vector<Quat> squadControlPoints(const std::vector<Quat>& q) {
    std::vector<Quat> s = q;
    for (std::size_t i = 1; i + 1 < q.size(); ++i) {
        const Quat inv = conjugate(q[i]);
        const Quat sum = log(q[i + 1] * inv) + log(q[i - 1] * inv);
        s[i] = exp(sum * -0.25) * q[i];
    }
    return s;
}

Quat squad(const Quat& q0, const Quat& q1, const Quat& s0, const Quat& s1, double h) {
    return slerpNoFlip(slerpNoFlip(q0, q1, h), slerpNoFlip(s0, s1, h), 2.0 * h * (1.0 - h));
}

std::unique_ptr<OrientationTrack> makeOrientationTrack(OrientationMode mode,
                                                       const OrientationKeys& keys) {
    validateKeys(keys.times, keys.rotations.size());
    std::vector<Quat> aligned;
    aligned.reserve(keys.rotations.size());
    for (const Quat& q : keys.rotations)
        aligned.push_back(normalize(q));
    aligned = alignHemispheres(std::move(aligned));

    switch (mode) {
        case OrientationMode::Slerp:
        case OrientationMode::Nlerp:
            return std::make_unique<SlerpTrack>(keys.times, std::move(aligned),
                                                mode == OrientationMode::Nlerp);
        case OrientationMode::Squad: {
            const std::vector<Quat> s = squadControlPoints(aligned);
            return std::make_unique<SquadTrack>(keys.times, aligned, s, s);
        }
        case OrientationMode::SquadTimed: {
            std::vector<Quat> outgoing, incoming;
            timedControlPoints(keys.times, aligned, outgoing, incoming);
            return std::make_unique<SquadTrack>(keys.times, aligned, outgoing, incoming);
        }
        case OrientationMode::Euler:
        case OrientationMode::LookAt:
            break;
    }
    throw std::invalid_argument("makeOrientationTrack: mode '" + std::string(toString(mode)) +
                                "' is not a quaternion track");
}

std::unique_ptr<OrientationTrack> makeEulerTrack(const EulerKeys& keys) {
    validateKeys(keys.times, keys.angles.size());
    return std::make_unique<EulerTrack>(keys);
}

}  // namespace flypath
