#include "rotation/segment_tracks.h"

#include <cmath>
#include <stdexcept>

#include "rotation/trig.h"

namespace flypath {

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

std::vector<Quat> alignedKeys(const std::vector<Quat>& rotations) {
    std::vector<Quat> aligned;
    aligned.reserve(rotations.size());
    for (const Quat& q : rotations)
        aligned.push_back(normalize(q));
    return alignHemispheres(std::move(aligned));
}

namespace {

Quat weighted(const Quat& a, double wa, const Quat& b, double wb) {
    return Quat(wa * a.w + wb * b.w, wa * a.x + wb * b.x, wa * a.y + wb * b.y, wa * a.z + wb * b.z);
}

}  // namespace

Arc::Arc(const Quat& a, const Quat& b) : from(a), to(b) {
    theta = arcAngle(a, b);
    cosTheta = std::cos(theta);
    inverseSin = theta > 1e-6 ? 1.0 / std::sin(theta) : 0.0;
}

Quat Arc::at(double h) const {
    if (inverseSin == 0.0)
        return slerpNoFlip(from, to, h);
    const double s = std::sin(h * theta), c = std::cos(h * theta);
    return weighted(from, c - cosTheta * s * inverseSin, to, s * inverseSin);
}

namespace {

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
        keyArcs_.reserve(keys.size());
        controlArcs_.reserve(keys.size());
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

}  // namespace

std::unique_ptr<OrientationTrack> makeSlerpTrack(std::vector<double> times,
                                                 std::vector<Quat> aligned, bool normalizedLinear) {
    return std::make_unique<SlerpTrack>(std::move(times), std::move(aligned), normalizedLinear);
}

std::unique_ptr<OrientationTrack> makeSquadTrack(std::vector<double> times,
                                                 const std::vector<Quat>& aligned,
                                                 const std::vector<Quat>& outgoing,
                                                 const std::vector<Quat>& incoming) {
    return std::make_unique<SquadTrack>(std::move(times), aligned, outgoing, incoming);
}

std::unique_ptr<OrientationTrack> makeEulerTrack(const EulerKeys& keys) {
    validateKeys(keys.times, keys.angles.size());
    return std::make_unique<EulerTrack>(keys);
}

}  // namespace flypath
