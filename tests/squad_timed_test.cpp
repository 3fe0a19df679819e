// squad-timed at every turn (issue 10): the angular velocity at each interior key is the
// same from both sides and equals the Bessel target, or, where no quadrangle point can
// give that target, a slower rate in the same direction with a warning at the key.

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <random>
#include <sstream>

#include "path/path_report.h"
#include "path/sampling.h"
#include "path_test_support.h"
#include "rotation/orientation_track.h"
#include "rotation/squad_control_points.h"
#include "test_support.h"

using namespace flypath;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;
using flypath::test::randomRotation;
using Side = OrientationTrack::Side;

namespace {

OrientationKeys keysOf(const CameraPath& path) {
    OrientationKeys keys;
    for (const Keyframe& k : path.keys) {
        keys.times.push_back(k.time);
        keys.rotations.push_back(k.orientation);
    }
    return keys;
}

/// The issue's path: 90 degrees of yaw in 0.1 s, then 10 degrees in 1 s.
const std::string kIssuePath = flypath::test::yamlLines({
    "fps: 1000",
    "interpolation: {orientation: squad-timed, position: linear}",
    "keys:",
    "  - {time: 0,   position: [0, 0, 0], euler: {order: YXZ, degrees: [0, 0, 0]}}",
    "  - {time: 0.1, position: [1, 0, 0], euler: {order: YXZ, degrees: [90, 0, 0]}}",
    "  - {time: 1.1, position: [2, 0, 0], euler: {order: YXZ, degrees: [100, 0, 0]}}",
});

/// Yaw in degrees of a rotation about +y, unwrapped towards `near`.
double yawNear(const Quat& q, double near) {
    const Vec3 forward = rotate(q, Vec3(0, 0, 1));
    double yaw = degrees(std::atan2(forward.x, forward.z));
    while (yaw < near - 180.0)
        yaw += 360.0;
    while (yaw > near + 180.0)
        yaw -= 360.0;
    return yaw;
}

}  // namespace

TEST_CASE("squad-timed on the issue's path keeps turning the same way through the key",
          "[squad-timed]") {
    const PathLoadResult loaded = flypath::test::parse(kIssuePath);
    REQUIRE_FALSE(hasErrors(loaded.diagnostics));
    const OrientationKeys keys = keysOf(loaded.path);
    const auto track = makeOrientationTrack(OrientationMode::SquadTimed, keys);
    const TimedControlPoints c = squadTimedControlPoints(keys);

    // The Bessel target: (1.0 * 90 / 0.1 + 0.1 * 10 / 1.0) / 1.1 = 819.09 deg/s about +y.
    CHECK_THAT(degrees(c.target[1].y), WithinRel((1.0 * 900.0 + 0.1 * 10.0) / 1.1, 1e-9));
    const Vec3 before = track->angularVelocity(0.1, Side::Before);
    const Vec3 after = track->angularVelocity(0.1, Side::After);
    INFO("before " << degrees(before.y) << " deg/s, after " << degrees(after.y) << " deg/s");
    CHECK(before.y > 0.0);
    CHECK(after.y > 0.0);
    CHECK_THAT(glm::distance(before, after), WithinAbs(0.0, 1e-3 * glm::length(before)));
    CHECK_THAT(glm::distance(before, c.achieved[1]), WithinAbs(0.0, 1e-6 * glm::length(before)));
    CHECK(std::abs(before.x) + std::abs(before.z) < 1e-9);

    // The target needs an outgoing control rotation beyond the limit (|X+| = 3.53 > 0.9 pi):
    // the fallback keeps the direction at 80% of the rate, and check says so at the key.
    CHECK(glm::length(c.achieved[1]) < glm::length(c.target[1]));
    CHECK_THAT(glm::length(c.achieved[1]) / glm::length(c.target[1]), WithinAbs(0.803, 0.001));
    REQUIRE_WARNING_AT(loaded, 5, 5,
                       "squad-timed: key 1 (line 5) cannot turn at its Bessel "
                       "target of 819.1 deg/s");
    CHECK(flypath::test::countOf(loaded.diagnostics, Severity::Warning) == 1);

    // The yaw never runs backwards through the short first segment; after the key it
    // overshoots the last key by nature (a large tangent next to a 10-degree turn) and
    // comes back: measured yaw 189.4, 89 degrees beyond 100, at 658 deg/s out of the key.
    double yaw = 0.0, previous = 0.0, highest = 0.0;
    for (double t = 0.0; t <= 1.1 + 1e-12; t += 1e-4) {
        yaw = yawNear(track->at(t), previous);
        if (t <= 0.1)
            CHECK(yaw >= previous - 1e-9);
        highest = std::max(highest, yaw);
        previous = yaw;
    }
    CHECK_THAT(yaw, WithinAbs(100.0, 1e-6));
    INFO("highest yaw " << highest);
    CHECK(highest > 100.0);
    CHECK(highest < 100.0 + 180.0);
}

TEST_CASE("squad-timed warns nowhere when the target is reachable (the same turns, even keys)",
          "[squad-timed]") {
    std::string text = kIssuePath;
    text.replace(text.find("time: 1.1"), 9, "time: 0.2");
    const PathLoadResult loaded = flypath::test::parse(text);
    REQUIRE_FALSE(hasErrors(loaded.diagnostics));
    CHECK(flypath::test::countOf(loaded.diagnostics, Severity::Warning) == 0);
}

namespace {

std::string number(double v) {
    std::ostringstream s;
    s.precision(17);
    s << v;
    return s.str();
}

/// One key of `q`, written in a random form (quaternion of either sign, Euler in any of
/// the 24 orders, axis-angle, or look_at when q has no roll).
std::string keyText(std::mt19937_64& rng, double time, const Quat& q, bool rollFree) {
    std::uniform_int_distribution<int> formPick(0, rollFree ? 3 : 2);
    std::ostringstream s;
    s << "  - {time: " << number(time) << ", position: [" << number(time) << ", 0, 0], ";
    switch (formPick(rng)) {
        case 0: {
            const Quat r = (rng() & 1u) ? q : -q;
            s << "quaternion: [" << number(r.w) << ", " << number(r.x) << ", " << number(r.y)
              << ", " << number(r.z) << "]";
            break;
        }
        case 1: {
            const auto& orders = allEulerSequences();
            const EulerSequence& seq = orders[rng() % orders.size()];
            const EulerAngles a = eulerFromQuat(seq, q);
            s << "euler: {order: " << seq.name() << ", degrees: [" << number(a.x) << ", "
              << number(a.y) << ", " << number(a.z) << "]}";
            break;
        }
        case 2: {
            const Vec3 v = rotationVector(q);
            const double angle = glm::length(v);
            const Vec3 axis = angle > 1e-12 ? v / angle : Vec3(0, 1, 0);
            s << "axis_angle: {axis: [" << number(axis.x) << ", " << number(axis.y) << ", "
              << number(axis.z) << "], degrees: " << number(degrees(angle)) << "}";
            break;
        }
        default: {
            const Vec3 forward = rotate(q, Vec3(0, 0, 1));
            s << "look_at: [" << number(time + forward.x) << ", " << number(forward.y) << ", "
              << number(forward.z) << "]";
            break;
        }
    }
    s << "}\n";
    return s.str();
}

}  // namespace

TEST_CASE(
    "squad-timed on random uneven paths: one angular velocity per key, the target or a "
    "warned fallback",
    "[squad-timed]") {
    std::mt19937_64 rng(1010);
    std::uniform_int_distribution<int> keyCount(3, 12);
    std::uniform_real_distribution<double> logInterval(std::log(0.05), std::log(2.0));
    std::uniform_real_distribution<double> turn(0.1, 2.6);  // radians per key, up to 150 deg
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    std::size_t interiorKeys = 0, fallbacks = 0;
    for (int path = 0; path < 200; ++path) {
        const int n = keyCount(rng);
        // Roll-free keys (yaw and pitch only) on every other path, so look_at appears.
        const bool rollFree = path % 2 == 0;
        std::string text = "fps: 24\ninterpolation: {orientation: squad-timed}\nkeys:\n";
        double time = 0.0;
        Quat q = randomRotation(rng);
        double yaw = unit(rng) * kPi, pitch = unit(rng) * 1.2;
        for (int i = 0; i < n; ++i) {
            if (rollFree) {
                q = quatFromAxisAngle(Vec3(0, 1, 0), yaw) * quatFromAxisAngle(Vec3(1, 0, 0), pitch);
            }
            text += keyText(rng, time, q, rollFree);
            time += std::exp(logInterval(rng));
            if (rollFree) {
                yaw += unit(rng) * 2.4;
                pitch = std::clamp(pitch + unit(rng) * 0.8, -1.3, 1.3);
            } else {
                q = quatFromAxisAngle(Vec3(unit(rng), unit(rng), unit(rng)) + Vec3(1e-3),
                                      turn(rng)) *
                    q;
            }
        }
        INFO("path " << path << ":\n" << text);
        const PathLoadResult loaded = flypath::test::parse(text);
        REQUIRE_FALSE(hasErrors(loaded.diagnostics));
        const OrientationKeys keys = keysOf(loaded.path);
        const auto track = makeOrientationTrack(OrientationMode::SquadTimed, keys);
        const TimedControlPoints c = squadTimedControlPoints(keys);
        for (std::size_t i = 1; i + 1 < keys.times.size(); ++i) {
            ++interiorKeys;
            const double t = keys.times[i];
            const Vec3 before = track->angularVelocity(t, Side::Before);
            const Vec3 after = track->angularVelocity(t, Side::After);
            const double scale = std::max(glm::length(c.target[i]), 1e-9);
            INFO("key " << i << ": target " << degrees(glm::length(c.target[i]))
                        << " deg/s, before " << degrees(glm::length(before)) << ", after "
                        << degrees(glm::length(after)));
            CHECK(glm::distance(before, after) <= 1e-3 * glm::length(before) + 1e-9);
            CHECK(glm::dot(before, after) >= 0.0);
            CHECK(glm::dot(after, c.target[i]) >= 0.0);
            const bool fellBack =
                glm::length(c.achieved[i]) < glm::length(c.target[i]) * (1 - 1e-12);
            fallbacks += fellBack ? 1 : 0;
            if (!fellBack)
                CHECK(glm::distance(after, c.target[i]) <= 1e-3 * scale);
            else
                CHECK(glm::distance(after, c.achieved[i]) <= 1e-3 * scale);
            // The warning is there exactly when the target was not met, at the key.
            const Keyframe& key = loaded.path.keys[i];
            CHECK(flypath::test::hasDiagnostic(loaded.diagnostics, Severity::Warning,
                                               key.where.line, key.where.column,
                                               "cannot turn at its Bessel target") == fellBack);
        }
        // No jumps inside segments: consecutive samples 1/4000 of a segment apart.
        for (std::size_t s = 0; s + 1 < keys.times.size(); ++s) {
            const double t0 = keys.times[s], t1 = keys.times[s + 1];
            Quat last = track->at(t0);
            for (int j = 1; j <= 4000; ++j) {
                const Quat now = track->at(t0 + (t1 - t0) * j / 4000.0);
                CHECK(flypath::test::rotationDistanceDegrees(last, now) < 5.0);
                last = now;
            }
        }
    }
    INFO(fallbacks << " fallbacks at " << interiorKeys << " interior keys");
    CHECK(fallbacks > 0);
    CHECK(fallbacks < interiorKeys / 4);
}

TEST_CASE("check's peak angular speed includes the key ends of each segment", "[report]") {
    const PathLoadResult loaded = flypath::test::parse(kIssuePath);
    REQUIRE_FALSE(hasErrors(loaded.diagnostics));
    const PathReport report = buildPathReport(loaded.path, 16);
    const auto& modes = report.modes;
    const auto timed = std::find(modes.begin(), modes.end(), OrientationMode::SquadTimed);
    REQUIRE(timed != modes.end());
    const std::size_t column = static_cast<std::size_t>(timed - modes.begin());
    // Segment 1 leaves the middle key at its fastest (658 deg/s, then slowing towards the
    // overshoot's turning point): the peak is that one-sided rate at the key.
    const auto track = makeOrientationTrack(OrientationMode::SquadTimed, keysOf(loaded.path));
    const double atKey = degrees(glm::length(track->angularVelocity(0.1, Side::After)));
    CHECK_THAT(report.segments[1].peakDegreesPerSecond[column], WithinRel(atKey, 1e-9));
    // Interior samples alone (1/32 of the segment in) read lower.
    CHECK(degrees(glm::length(track->angularVelocity(0.1 + 1.0 / 32))) < atKey - 1.0);
}

TEST_CASE("look-at warns on the roll rate, with its threshold, not on the angle to up",
          "[yaml][look-at]") {
    // The camera passes under a target 10 units up and 0.5 aside: the view comes within
    // 2.9 degrees of up, outside the old 2-degree warning, and rolls at hundreds of deg/s.
    const std::string text = flypath::test::yamlLines({
        "interpolation: {orientation: look-at, position: linear}",
        "keys:",
        "  - {time: 0, position: [-3, 0, 0], look_at: [0, 10, 0.5]}",
        "  - {time: 1, position: [3, 0, 0], look_at: [0, 10, 0.5]}",
    });
    const PathLoadResult near = flypath::test::parse(text);
    REQUIRE_FALSE(hasErrors(near.diagnostics));
    REQUIRE_WARNING_AT(near, 3, 5, "the camera rolls at up to");
    REQUIRE_WARNING_AT(near, 3, 5, "the warning starts at 90 deg/s");
    // The same pass 5 units aside rolls slower than the threshold: no warning.
    std::string wide = text;
    for (std::size_t at = wide.find("0.5]"); at != std::string::npos; at = wide.find("0.5]"))
        wide.replace(at, 4, "5]");
    const PathLoadResult far = flypath::test::parse(wide);
    REQUIRE_FALSE(hasErrors(far.diagnostics));
    INFO(flypath::test::dump(far.diagnostics));
    CHECK(flypath::test::countOf(far.diagnostics, Severity::Warning) == 0);
}
