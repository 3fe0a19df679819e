#include "path/path_checks.h"

#include <algorithm>
#include <cmath>

#include "core/number_format.h"
#include "core/parallel_tasks.h"
#include "core/usable_cpus.h"
#include "path/arc_length.h"
#include "path/follow.h"
#include "path/path_file.h"
#include "path/position_curve.h"
#include "path/sampling.h"
#include "rotation/rotation_spline.h"
#include "rotation/squad_control_points.h"

namespace flypath {
namespace {

constexpr double kGimbalWarningDegrees = 5.0;
/// Under look-at, a roll (about the view axis) faster than this is worth a warning: a
/// quarter turn per second. Near `up` the roll rate grows without bound, and it is the rate,
/// not the angle to `up`, that shows on screen.
constexpr double kRollRateWarningDegreesPerSecond = 90.0;
/// Segments a thread takes at a time in the checks that sample every segment.
constexpr std::size_t kCheckChunkSegments = 256;

/// A number in a message: fixedNumber without a "-0" (the sign of a zero means nothing
/// there).
std::string fixed(double v, int decimals = 1) {
    return fixedNumber(v, decimals, NegativeZero::AsZero);
}

std::string axisText(const Vec3& v) {
    return vectorText(v, [](double c) { return fixed(c, 3); });
}

Diagnostic warningAt(const Keyframe& key, std::string message) {
    return {Severity::Warning, key.where, std::move(message)};
}

Diagnostic errorAt(const Keyframe& key, std::string message) {
    return {Severity::Error, key.where, std::move(message)};
}

char axisLetter(const EulerSequence& seq, int channel) {
    const char letters[] = {'x', 'y', 'z'};
    const char c = letters[seq.axes[static_cast<std::size_t>(channel)]];
    return seq.intrinsic ? static_cast<char>(c - 'a' + 'A') : c;
}

const char* kOrdinals[] = {"first", "second", "third"};

/// Turns of 180 degrees or more between consecutive keys, for quaternion modes.
void checkHalfTurns(const CameraPath& path, OrientationMode mode, std::vector<Diagnostic>& out) {
    for (std::size_t i = 1; i < path.keys.size(); ++i) {
        const Keyframe& a = path.keys[i - 1];
        const Keyframe& b = path.keys[i];
        // Two keys of the same signed form (quaternion, Euler, axis-angle) say
        // by their numbers which way round they mean: 0 -> 270 degrees of yaw, a
        // quaternion in the far hemisphere. Across forms (or with look_at) each
        // key's sign is its own convention, and only an exact half turn is
        // ambiguous.
        const bool signedForms = a.form == b.form && a.form != OrientationForm::LookAt;
        double d = dot(a.orientation, b.orientation);
        if (!signedForms)
            d = std::fabs(d);
        const double written = degrees(2.0 * std::acos(std::clamp(d, -1.0, 1.0)));
        if (written < 180.0 - 1e-6)
            continue;
        Quat turn = b.orientation * conjugate(a.orientation);
        if (turn.w < 0.0)
            turn = -turn;
        const double shortest = std::min(written, 360.0 - written);
        Vec3 axis(turn.x, turn.y, turn.z);
        if (glm::length(axis) > 0.0)
            axis = glm::normalize(axis);
        const std::string direction = describeTurnDirection(rotate(conjugate(a.orientation), axis));
        const std::string way = "about the world axis " + axisText(axis) +
                                (direction.empty() ? std::string() : " (" + direction + ")");
        const std::string modeName(toString(mode));
        std::string message;
        if (shortest >= 180.0 - 1e-6) {
            message = describeKey(path, i) + " is a half turn (180 degrees) from " +
                      describeKey(path, i - 1) + ": both ways round are equally short; " +
                      modeName + " turns " + way + ". Add a key in between to choose the way";
        } else {
            message = describeKey(path, i) + " is written " + fixed(written) +
                      " degrees round from " + describeKey(path, i - 1) + "; " + modeName +
                      " takes the shorter way: " + fixed(shortest) + " degrees " + way +
                      ". Add a key in between if you meant the long way";
        }
        out.push_back(warningAt(b, message));
    }
}

/// squad-timed and tcb keys whose requested angular velocity no quadrangle point can give
/// (see TimedControlPoints): the key turns slower there, the same way. On a closed path
/// the seam is checked once, at the first key.
void checkControlPointLimits(const CameraPath& path, OrientationMode mode,
                             std::vector<Diagnostic>& out) {
    const OrientationKeys keys = orientationKeys(path);
    const TimedControlPoints c = mode == OrientationMode::Tcb
                                     ? tcbControlPoints(keys, tcbParameters(path), trackEnds(path))
                                     : squadTimedControlPoints(keys, trackEnds(path));
    const std::size_t n = path.keys.size();
    for (std::size_t i = 0; i + 1 < n; ++i) {
        if (!(c.scale[i] < 1.0))
            continue;
        const double target = degrees(glm::length(c.target[i]));
        const double achieved = degrees(glm::length(c.achieved[i]));
        const double before = i == 0 ? path.keys[n - 1].time - path.keys[n - 2].time
                                     : path.keys[i].time - path.keys[i - 1].time;
        const std::string wanted =
            mode == OrientationMode::Tcb ? "its Kochanek-Bartels rate" : "its Bessel target";
        out.push_back(warningAt(
            path.keys[i],
            std::string(toString(mode)) + ": " + describeKey(path, i) + " cannot turn at " +
                wanted + " of " + fixed(target) + " deg/s (intervals of " + fixed(before, 3) +
                " s and " + fixed(path.keys[i + 1].time - path.keys[i].time, 3) +
                " s either side): a SQUAD control point reaches at most " +
                fixed(degrees(2.0 * kSquadTimedControlLimit)) +
                " degrees from its key. It turns at " + fixed(achieved) +
                " deg/s instead, the same way. Even out the key times or add a key to get the "
                "full rate"));
    }
}

/// The spline has no solution for some keys (splineSolvable): an error at the
/// segment that turns fastest on average, the likeliest cause.
void checkSplineRates(const CameraPath& path, std::vector<Diagnostic>& out) {
    if (splineSolvable(orientationKeys(path), trackEnds(path)))
        return;
    std::size_t fastest = 0;
    double fastestRate = -1.0;
    for (std::size_t i = 0; i + 1 < path.keys.size(); ++i) {
        const double turn = angleBetween(path.keys[i].orientation, path.keys[i + 1].orientation);
        const double rate = turn / (path.keys[i + 1].time - path.keys[i].time);
        if (rate > fastestRate) {
            fastest = i;
            fastestRate = rate;
        }
    }
    const double seconds = path.keys[fastest + 1].time - path.keys[fastest].time;
    out.push_back(errorAt(
        path.keys[fastest],
        "orientation: spline has no solution for these keys: the iteration for its angular "
        "rates diverges, as scipy's RotationSpline does on them. Its fastest segment, " +
            describeKey(path, fastest) + " to " + describeKey(path, fastest + 1) + ", turns " +
            fixed(degrees(fastestRate * seconds)) + " degrees in " + fixed(seconds, 3) +
            " s. Space such keys further apart in time, or use squad-timed or squad"));
}

/// Euler sweeps of 180 degrees or more per channel, and keys near gimbal lock.
void checkEulerKeys(const CameraPath& path, std::vector<Diagnostic>& out) {
    const EulerSequence& seq = path.eulerOrder;
    const std::vector<EulerAngles> angles = eulerKeyAngles(path);
    for (std::size_t i = 0; i < path.keys.size(); ++i) {
        if (i > 0) {
            std::string sweeps;
            for (int c = 0; c < 3; ++c) {
                const double delta = angles[i][c] - angles[i - 1][c];
                if (std::fabs(delta) < 180.0 - 1e-6)
                    continue;
                if (!sweeps.empty())
                    sweeps += ", ";
                sweeps += std::string("the ") + kOrdinals[c] + " angle (about " +
                          axisLetter(seq, c) + ") by " + fixed(std::fabs(delta)) + " degrees (" +
                          fixed(angles[i - 1][c]) + " -> " + fixed(angles[i][c]) + ")";
            }
            if (!sweeps.empty()) {
                const double shortest =
                    degrees(angleBetween(path.keys[i - 1].orientation, path.keys[i].orientation));
                out.push_back(warningAt(
                    path.keys[i], "orientation: euler sweeps the " + seq.name() + " angles from " +
                                      describeKey(path, i - 1) + " as written: " + sweeps +
                                      "; the quaternion modes turn " + fixed(shortest) +
                                      " degrees the short way. Add a key in between to remove "
                                      "the doubt"));
            }
        }
        const double distance = gimbalLockDistanceDegrees(seq, angles[i]);
        if (distance < kGimbalWarningDegrees) {
            out.push_back(warningAt(
                path.keys[i],
                describeKey(path, i) + " is " + fixed(distance, 2) +
                    " degrees from gimbal lock in " + seq.name() + " (middle angle " +
                    fixed(angles[i][1], 2) +
                    "): near it, per-channel Euler interpolation swings the first and third "
                    "angles (about " +
                    axisLetter(seq, 0) + " and " + axisLetter(seq, 2) +
                    ") fast; squad or slerp do not"));
        }
    }
}

/// Under look-at: the fastest roll about the view axis in each segment (key ends included,
/// one-sided), a warning above kRollRateWarningDegreesPerSecond.
void checkLookAtRollRate(const CameraPath& path, std::vector<Diagnostic>& out) {
    const PathSampler sampler(path, OrientationMode::LookAt);
    const std::vector<double> keyTimes = sampler.keyTimes();
    constexpr int kSamples = 256;
    // 257 poses and velocities a segment were most of a long look-at path's load
    // time: the segments are shared among the threads, each writing only its own.
    const std::size_t segments = path.keys.size() - 1;
    std::vector<double> fastest(segments, 0.0);
    std::vector<double> fastestAt(keyTimes.begin(), keyTimes.end() - 1);
    const std::size_t chunks = (segments + kCheckChunkSegments - 1) / kCheckChunkSegments;
    runTasks(chunks, usableCpuCount(), [&](std::size_t chunk) {
        const std::size_t end = std::min(segments, (chunk + 1) * kCheckChunkSegments);
        for (std::size_t i = chunk * kCheckChunkSegments; i < end; ++i) {
            for (int j = 0; j <= kSamples; ++j) {
                const double t = keyTimes[i] + (keyTimes[i + 1] - keyTimes[i]) * j / kSamples;
                const OrientationTrack::Side side = j == 0 ? OrientationTrack::Side::After
                                                    : j == kSamples
                                                        ? OrientationTrack::Side::Before
                                                        : OrientationTrack::Side::Central;
                const Vec3 forward = rotate(sampler.poseAt(t).orientation, Vec3(0, 0, 1));
                const double roll =
                    std::fabs(degrees(glm::dot(sampler.angularVelocity(t, side), forward)));
                if (roll > fastest[i]) {
                    fastest[i] = roll;
                    fastestAt[i] = t;
                }
            }
        }
    });
    for (std::size_t i = 0; i < segments; ++i) {
        if (fastest[i] > kRollRateWarningDegreesPerSecond) {
            out.push_back(warningAt(
                path.keys[i], "orientation: look-at: between " + describeKey(path, i) + " and " +
                                  describeKey(path, i + 1) + " the camera rolls at up to " +
                                  fixed(fastest[i]) + " deg/s (near t = " + fixed(fastestAt[i], 3) +
                                  " s; the warning starts at " +
                                  fixed(kRollRateWarningDegreesPerSecond, 0) +
                                  " deg/s): the view passes close to the interpolated up there"));
        }
    }
}

/// Under look-at: the view direction must stay defined between keys.
void checkLookAtBetweenKeys(const CameraPath& path, std::vector<Diagnostic>& out) {
    const PathCurves curves(path);
    constexpr int kSamples = 256;
    for (std::size_t i = 0; i + 1 < path.keys.size(); ++i) {
        const double t0 = path.keys[i].time;
        const double t1 = path.keys[i + 1].time;
        double smallestAngle = 90.0;
        double smallestAt = t0;
        bool reachesTarget = false;
        double reachesAt = t0;
        for (int j = 1; j < kSamples; ++j) {
            const double t = t0 + (t1 - t0) * j / kSamples;
            const Vec3 position = curves.position(t);
            const Vec3 target = curves.target(t);
            const Vec3 forward = target - position;
            const double scale = std::max({1.0, glm::length(position), glm::length(target)});
            if (glm::length(forward) <= 1e-6 * scale) {
                reachesTarget = true;
                reachesAt = t;
                break;
            }
            const Vec3 up = curves.up(t);
            if (!(glm::length(up) > PathLimits::minVectorLength))
                continue;
            const double sine =
                glm::length(glm::cross(glm::normalize(forward), glm::normalize(up)));
            const double angle = degrees(std::asin(std::min(1.0, sine)));
            if (angle < smallestAngle) {
                smallestAngle = angle;
                smallestAt = t;
            }
        }
        const std::string between =
            "between " + describeKey(path, i) + " and " + describeKey(path, i + 1);
        if (reachesTarget) {
            out.push_back(
                errorAt(path.keys[i], "orientation: look-at: " + between +
                                          " the camera reaches its interpolated look_at target "
                                          "(near t = " +
                                          fixed(reachesAt, 3) +
                                          " s), where the view direction is undefined"));
        } else if (smallestAngle < 1e-4) {
            out.push_back(errorAt(path.keys[i], "orientation: look-at: " + between +
                                                    " the view direction becomes parallel to the "
                                                    "interpolated up (near t = " +
                                                    fixed(smallestAt, 3) +
                                                    " s), where the roll is undefined"));
        }
    }
    if (!hasErrors(out))
        checkLookAtRollRate(path, out);
}

/// `speed: constant` spends no time where the camera does not move.
void checkConstantSpeed(const CameraPath& path, std::vector<Diagnostic>& out) {
    const PathCurves curves(path);
    const ArcLengthTable lengths(curves, 64, ArcLengthTable::Detail::Keys);
    const double total = lengths.totalLength();
    if (!(total > 0.0)) {
        out.push_back(warningAt(path.keys.front(),
                                "speed: constant, but the camera never moves; the key times are "
                                "used as written"));
        return;
    }
    for (std::size_t i = 0; i + 1 < path.keys.size(); ++i) {
        if (lengths.segmentLength(i) > 1e-6 * total)
            continue;
        const Keyframe& a = path.keys[i];
        const Keyframe& b = path.keys[i + 1];
        const double turn = degrees(angleBetween(a.orientation, b.orientation));
        if (turn < 1e-6 && a.fov == b.fov)
            continue;
        out.push_back(warningAt(
            b, "speed: constant: the camera does not move between " + describeKey(path, i) +
                   " and " + describeKey(path, i + 1) + ", so what happens there (a " +
                   fixed(turn) + " degree turn" + (a.fov != b.fov ? ", a zoom" : "") +
                   ") takes no time and jumps. Move the camera a little, or use speed: keyed"));
    }
}

}  // namespace

std::string describeKey(const CameraPath& path, std::size_t index) {
    std::string text = "key " + std::to_string(index);
    if (index < path.keys.size() && path.keys[index].where.line > 0) {
        text += " (line " + std::to_string(path.keys[index].where.line) + ")";
    }
    return text;
}

std::string describeTurnDirection(const Vec3& localAxis) {
    const double length = glm::length(localAxis);
    if (!(length > 0.0))
        return "";
    const Vec3 a = localAxis / length;
    // q rotates camera-local axes into world axes, in POV-Ray's frame (+x right,
    // +y up, +z forward): a positive turn about local +y takes forward to the
    // right, about +x forward goes down, about +z the right side goes up.
    if (a.y > 0.9)
        return "a turn to the right";
    if (a.y < -0.9)
        return "a turn to the left";
    if (a.x > 0.9)
        return "pitching down";
    if (a.x < -0.9)
        return "pitching up";
    if (a.z > 0.9)
        return "rolling anticlockwise";
    if (a.z < -0.9)
        return "rolling clockwise";
    return "";
}

namespace {

/// Messages about a mode the command line chose (`--orientation look-at`) say
/// so, instead of "orientation: look-at" as if the file had chosen it.
void attributeMode(const CameraPath& path, OrientationMode mode, std::vector<Diagnostic>& out) {
    if (mode == path.orientation)
        return;
    const std::string fromFile = "orientation: " + std::string(toString(mode));
    for (Diagnostic& d : out) {
        if (d.message.rfind(fromFile, 0) == 0) {
            d.message = "--orientation " + std::string(toString(mode)) +
                        " (given on the command line)" + d.message.substr(fromFile.size());
        }
    }
}

}  // namespace

std::vector<Diagnostic> lookAtRequirementErrors(const CameraPath& path, OrientationMode mode,
                                                const std::vector<bool>& keyHasForm) {
    std::vector<Diagnostic> errors;
    if (mode != OrientationMode::LookAt)
        return errors;
    for (std::size_t i = 0; i < path.keys.size(); ++i) {
        const Keyframe& key = path.keys[i];
        if (key.lookAt || (i < keyHasForm.size() && !keyHasForm[i]))
            continue;
        errors.push_back(errorAt(key, "orientation: look-at needs a 'look_at' in every key; " +
                                          describeKey(path, i) + " is oriented by '" +
                                          std::string(toString(key.form)) + "' instead"));
    }
    attributeMode(path, mode, errors);
    return errors;
}

std::vector<Diagnostic> checkPathForMode(const CameraPath& path, OrientationMode mode) {
    std::vector<Diagnostic> out =
        lookAtRequirementErrors(path, mode, std::vector<bool>(path.keys.size(), true));
    if (!out.empty() || path.keys.size() < 2)
        return out;
    checkFollow(path, mode, out);
    if (hasErrors(out) || mode == OrientationMode::Follow) {
        // follow ignores the keys' orientations: nothing of theirs to check.
    } else if (mode == OrientationMode::LookAt) {
        checkLookAtBetweenKeys(path, out);
    } else if (mode == OrientationMode::Euler) {
        checkEulerKeys(path, out);
    } else {
        checkHalfTurns(path, mode, out);
        if (mode == OrientationMode::SquadTimed || mode == OrientationMode::Tcb)
            checkControlPointLimits(path, mode, out);
        if (mode == OrientationMode::Spline)
            checkSplineRates(path, out);
    }
    if (path.speed == SpeedMode::Constant)
        checkConstantSpeed(path, out);
    attributeMode(path, mode, out);
    std::stable_sort(out.begin(), out.end(), [](const Diagnostic& a, const Diagnostic& b) {
        return a.where.line != b.where.line ? a.where.line < b.where.line
                                            : a.where.column < b.where.column;
    });
    return out;
}

}  // namespace flypath
