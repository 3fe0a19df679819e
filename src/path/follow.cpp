#include "path/follow.h"

#include <algorithm>
#include <cmath>

#include "path/path_checks.h"

namespace flypath {
namespace {

constexpr double kGravity = 9.81;  ///< m/s^2: one scene unit is one metre
/// Half the width of the second difference that measures the lateral acceleration, in
/// seconds (at most an eighth of the path). The position curves are C1 only, so their
/// acceleration jumps at keys; differencing over +-0.25 s spreads each jump into a
/// continuous ramp over half a second (a triangle filter; over +-0.1 s a 20 degree bank
/// swung in at 100 deg/s), and on a circle flown at angular rate w it reads low by only
/// (w h)^2 / 12 (5e-3 of the acceleration at w = 1 rad/s).
constexpr double kBankWindow = 0.25;

/// The fastest secant speed between keys: what "still" is measured against.
double secantSpeedScale(const CameraPath& path) {
    double fastest = 0.0;
    for (std::size_t i = 0; i + 1 < path.keys.size(); ++i) {
        const double d = glm::length(path.keys[i + 1].position - path.keys[i].position);
        fastest = std::max(fastest, d / (path.keys[i + 1].time - path.keys[i].time));
    }
    return fastest;
}

/// `times` without the repeats: under `speed: constant` a segment where the camera waits
/// takes no time, and the track's finite differences need segments of some length.
std::vector<double> distinctTimes(std::vector<double> times) {
    times.erase(std::unique(times.begin(), times.end()), times.end());
    return times;
}

}  // namespace

Quat applyRoll(const Quat& q, double rollDegrees) {
    if (rollDegrees == 0.0)
        return q;
    // About the camera's own +z (its view axis): a negative angle there turns +y to +x.
    return q * quatFromAxisAngle(Vec3(0.0, 0.0, 1.0), -radians(rollDegrees));
}

FollowTrack::FollowTrack(const CameraPath& path, const PathCurves& curves,
                         std::vector<double> keyTimes, std::function<double(double)> curveTime)
    : OrientationTrack(distinctTimes(std::move(keyTimes))),
      curves_(curves),
      curveTime_(std::move(curveTime)),
      settings_(path.follow),
      closed_(path.closed) {
    const double scale = secantSpeedScale(path);
    if (!(scale > 0.0)) {
        throw Error(ExitCode::BadInput,
                    "orientation: follow needs a camera that moves; every key of this path is "
                    "at the same position");
    }
    stillSpeed_ = 1e-9 * scale;
    // A segment whose ends coincide and whose curve stays there (zero tangents, as a
    // linear segment between repeated positions): the camera waits.
    constexpr int kProbes = 8;
    const std::vector<double>& knots = curves_.times();
    for (std::size_t i = 0; i + 1 < knots.size(); ++i) {
        bool still = true;
        for (int j = 0; j <= kProbes && still; ++j)
            still = !movesAt(knots[i] + (knots[i + 1] - knots[i]) * j / kProbes);
        stationary_.push_back(still);
    }
}

std::size_t FollowTrack::curveSegmentAt(double u) const {
    const std::vector<double>& knots = curves_.times();
    const auto after = std::upper_bound(knots.begin() + 1, knots.end() - 1, u);
    return static_cast<std::size_t>(after - knots.begin()) - 1;
}

bool FollowTrack::movesAt(double u) const {
    const std::vector<double>& knots = curves_.times();
    return glm::length(curves_.velocity(std::clamp(u, knots.front(), knots.back()))) > stillSpeed_;
}

Vec3 FollowTrack::travelDirection(double u) const {
    u = std::clamp(u, curves_.times().front(), curves_.times().back());
    const Vec3 v = curves_.velocity(u);
    if (glm::length(v) > stillSpeed_)
        return v / glm::length(v);
    return heldDirection(u);
}

/// The first direction found walking from `from` in `sign`'s direction (-1 back, +1 on):
/// steps of 1e-9 of the path, doubling, past whole segments where the camera waits. A
/// zero vector when the camera does not move that way.
Vec3 FollowTrack::probeDirection(double from, double sign) const {
    const std::vector<double>& knots = curves_.times();
    const double span = knots.back() - knots.front();
    double s = from;
    for (std::size_t guard = 0; guard <= knots.size(); ++guard) {
        const std::size_t i = curveSegmentAt(s);
        if (!stationary_[i])
            break;
        if ((sign < 0.0 && i == 0) || (sign > 0.0 && i + 2 == knots.size()))
            return Vec3(0.0);
        s = sign < 0.0 ? knots[i] - 1e-12 * span : knots[i + 1] + 1e-12 * span;
    }
    for (double step = 1e-9 * span; step <= 2.0 * span; step *= 2.0) {
        const double probe = s + sign * step;
        if (probe < knots.front() || probe > knots.back())
            break;
        const Vec3 v = curves_.velocity(probe);
        if (glm::length(v) > stillSpeed_)
            return v / glm::length(v);
    }
    return Vec3(0.0);
}

Vec3 FollowTrack::heldDirection(double u) const {
    const Vec3 back = probeDirection(u, -1.0);
    if (glm::length(back) > 0.0)
        return back;
    // Still from the start: the first direction it will move in.
    const Vec3 on = probeDirection(u, 1.0);
    return glm::length(on) > 0.0 ? on : Vec3(0.0, 0.0, 1.0);
}

/// The camera's position at path time t (a closed path wraps around).
Vec3 FollowTrack::positionAt(double t) const {
    if (closed_) {
        const double period = endTime() - startTime();
        t = startTime() + std::fmod(std::fmod(t - startTime(), period) + period, period);
    }
    return curves_.position(curveTime_(std::clamp(t, startTime(), endTime())));
}

/// Where the camera points before bank and roll: the curve's point look_ahead seconds on
/// (beyond an open path's end, along its last direction at its last speed), or the
/// direction of travel.
Vec3 FollowTrack::aim(double t) const {
    const double u = curveTime_(t);
    if (settings_.lookAhead > 0.0) {
        const double ahead = t + settings_.lookAhead;
        Vec3 target = positionAt(ahead);
        if (!closed_ && ahead > endTime()) {
            const double h = 1e-4 * (endTime() - startTime());
            const double endSpeed =
                glm::length(positionAt(endTime()) - positionAt(endTime() - h)) / h;
            target += travelDirection(curves_.times().back()) * (endSpeed * (ahead - endTime()));
        }
        const Vec3 toTarget = target - curves_.position(u);
        if (glm::length(toTarget) > stillSpeed_ * settings_.lookAhead)
            return toTarget / glm::length(toTarget);
    }
    return travelDirection(u);
}

Vec3 FollowTrack::levelRight(const Vec3& forward, const Vec3& up) {
    Vec3 right = glm::cross(up, forward);
    if (glm::length(right) < 1e-9 * glm::length(up)) {
        // Flying along up itself: any level is as good; keep one that is defined.
        right = glm::cross(std::abs(forward.z) < 0.9 ? Vec3(0, 0, 1) : Vec3(1, 0, 0), forward);
    }
    return glm::normalize(right);
}

double FollowTrack::bankDegrees(double t) const {
    if (settings_.bank == 0.0)
        return 0.0;
    t = std::clamp(t, startTime(), endTime());
    const double h = std::min(kBankWindow, (endTime() - startTime()) / 8.0);
    const double c = closed_ ? t : std::clamp(t, startTime() + h, endTime() - h);
    const Vec3 acceleration =
        (positionAt(c + h) - 2.0 * positionAt(c) + positionAt(c - h)) / (h * h);
    const Vec3 forward = aim(t);
    const double lateral = glm::dot(acceleration, levelRight(forward, curves_.up(curveTime_(t))));
    const double bank = degrees(std::atan(settings_.bank * lateral / kGravity));
    return std::clamp(bank, -settings_.maxBankDegrees, settings_.maxBankDegrees);
}

Quat FollowTrack::at(double t) const {
    t = std::clamp(t, startTime(), endTime());
    const double u = curveTime_(t);
    const Vec3 forward = aim(t);
    const Vec3 right = levelRight(forward, curves_.up(u));
    const Quat level = quatFromMatrix(Mat3(right, glm::cross(forward, right), forward));
    return applyRoll(level, bankDegrees(t) + curves_.roll(u));
}

void checkFollow(const CameraPath& path, OrientationMode mode, std::vector<Diagnostic>& out) {
    if (mode != OrientationMode::Follow) {
        for (std::size_t i = 0; i < path.keys.size(); ++i) {
            if (path.keys[i].hasOrientation)
                continue;
            out.push_back({Severity::Error, path.keys[i].where,
                           "orientation: " + std::string(toString(mode)) +
                               " needs an orientation in every key (look_at, quaternion, euler "
                               "or axis_angle); " +
                               describeKey(path, i) +
                               " has none (only orientation: follow does without)"});
        }
        return;
    }
    if (!(secantSpeedScale(path) > 0.0)) {
        out.push_back({Severity::Error, path.keys.front().where,
                       "orientation: follow needs a camera that moves; every key of this "
                       "path is at the same position"});
        return;
    }
    const PathCurves curves(path);
    const FollowTrack track(path, curves, curves.times(), [](double t) { return t; });
    for (std::size_t i = 0; i < path.keys.size(); ++i) {
        const double t = path.keys[i].time;
        const bool repeated = i > 0 && path.keys[i].position == path.keys[i - 1].position;
        if (track.movesAt(t) && !repeated)
            continue;
        out.push_back({Severity::Warning, path.keys[i].where,
                       "orientation: follow: the camera stops at " + describeKey(path, i) +
                           (repeated ? " (it repeats the position of the key before)" : "") +
                           ", where its direction of travel is undefined; follow holds the last "
                           "direction it moved in"});
    }
}

}  // namespace flypath
