#include "rotation/orientation_track.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "rotation/rotation_spline.h"
#include "rotation/segment_tracks.h"
#include "rotation/squad_control_points.h"

namespace flypath {
namespace {

/// The rotation vector that takes `from` to `to` in world terms: 2 log(to from^-1).
Vec3 worldDelta(const Quat& from, const Quat& to) {
    Quat r = to * conjugate(from);
    if (r.w < 0.0)
        r = -r;
    return 2.0 * vectorPart(log(r));
}

}  // namespace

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

std::unique_ptr<OrientationTrack> makeOrientationTrack(OrientationMode mode,
                                                       const OrientationKeys& keys,
                                                       TrackEnds ends) {
    validateKeys(keys.times, keys.rotations.size());
    std::vector<Quat> aligned = alignedKeys(keys.rotations);

    switch (mode) {
        case OrientationMode::Slerp:
        case OrientationMode::Nlerp:
            return makeSlerpTrack(keys.times, std::move(aligned), mode == OrientationMode::Nlerp);
        case OrientationMode::Squad: {
            const std::vector<Quat> s = squadControlPoints(keys.times, aligned, ends);
            return makeSquadTrack(keys.times, aligned, s, s);
        }
        case OrientationMode::SquadTimed: {
            const TimedControlPoints c = squadTimedControlPoints(keys.times, aligned, ends);
            return makeSquadTrack(keys.times, aligned, c.outgoing, c.incoming);
        }
        case OrientationMode::Spline:
            return makeSplineTrack(keys, ends);
        case OrientationMode::Tcb:
            return makeTcbTrack(keys, {}, ends);
        case OrientationMode::Euler:
        case OrientationMode::LookAt:
        case OrientationMode::Follow:
            break;
    }
    throw std::invalid_argument("makeOrientationTrack: mode '" + std::string(toString(mode)) +
                                "' is not a quaternion track");
}

}  // namespace flypath
