// orientation: follow (direction of travel, look-ahead, bank), key roll, and their
// errors and warnings at the field.

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "commands/export_command.h"
#include "core/atomic_file.h"
#include "path/follow.h"
#include "path/sampling.h"
#include "path_test_support.h"
#include "render_test_support.h"
#include "report/motion_plots.h"
#include "report/path_motion.h"

using namespace flypath;
using flypath::test::dump;
using flypath::test::parse;
using flypath::test::yamlLines;

namespace {

Keyframe keyAt(double time, const Vec3& position) {
    Keyframe k;
    k.time = time;
    k.position = position;
    k.hasOrientation = false;
    return k;
}

CameraPath followPath(std::vector<Keyframe> keys) {
    CameraPath p;
    p.keys = std::move(keys);
    p.orientation = OrientationMode::Follow;
    return p;
}

/// Uneven times and distances, climbing and turning.
CameraPath unevenPath() {
    return followPath({keyAt(0.0, Vec3(0, 0, 0)), keyAt(0.5, Vec3(1, 0.5, 2)),
                       keyAt(3.0, Vec3(6, 1, 3)), keyAt(3.5, Vec3(6.5, 1, 5)),
                       keyAt(6.0, Vec3(2, 0, 9))});
}

/// A closed circle of radius r in the horizontal plane, flown at constant speed over
/// `duration`, anticlockwise seen from above when `anticlockwise`.
CameraPath circlePath(double r, double duration, bool anticlockwise) {
    constexpr int kKeys = 96;
    std::vector<Keyframe> keys;
    for (int i = 0; i <= kKeys; ++i) {
        const double a = 2.0 * kPi * (i % kKeys) / kKeys * (anticlockwise ? 1.0 : -1.0);
        // The test finds the turn's inside from the geometry, whichever way it turns.
        keys.push_back(keyAt(duration * i / kKeys, Vec3(r * std::cos(a), 2.0, r * std::sin(a))));
    }
    CameraPath p = followPath(std::move(keys));
    p.closed = true;
    p.speed = SpeedMode::Constant;
    return p;
}

Vec3 forwardOf(const Quat& q) {
    return rotate(q, Vec3(0, 0, 1));
}
Vec3 upOf(const Quat& q) {
    return rotate(q, Vec3(0, 1, 0));
}
Vec3 rightOf(const Quat& q) {
    return rotate(q, Vec3(1, 0, 0));
}

double angleDegrees(const Vec3& a, const Vec3& b) {
    return degrees(std::atan2(glm::length(glm::cross(a, b)), glm::dot(a, b)));
}

}  // namespace

TEST_CASE("follow without look-ahead looks along the finite-difference velocity", "[follow]") {
    for (SpeedMode speed : {SpeedMode::Keyed, SpeedMode::Constant}) {
        CameraPath path = unevenPath();
        path.speed = speed;
        const PathSampler sampler(path, OrientationMode::Follow);
        double worst = 0.0;
        for (int i = 0; i <= 600; ++i) {
            const double t = 6.0 * i / 600.0;
            const double h = 1e-6;
            const double a = std::max(0.0, t - h);
            const double b = std::min(6.0, t + h);
            const Vec3 velocity = sampler.poseAt(b).position - sampler.poseAt(a).position;
            const Pose pose = sampler.poseAt(t);
            worst = std::max(worst, angleDegrees(forwardOf(pose.orientation), velocity));
            // No bank asked: the camera stays level (its right is horizontal).
            CHECK(std::abs(rightOf(pose.orientation).y) < 1e-12);
            CHECK(upOf(pose.orientation).y > 0.0);
        }
        std::printf("follow, speed %s: worst angle to the finite-difference velocity %.3g deg\n",
                    std::string(toString(speed)).c_str(), worst);
        CHECK(worst < 0.01);
    }
}

TEST_CASE("follow with look_ahead aims at the curve point S seconds ahead", "[follow]") {
    CameraPath path = unevenPath();
    path.follow.lookAhead = 0.75;
    const PathSampler sampler(path, OrientationMode::Follow);
    for (int i = 0; i <= 40; ++i) {
        const double t = 5.0 * i / 40.0;
        const Vec3 towards = sampler.poseAt(t + 0.75).position - sampler.poseAt(t).position;
        CHECK(angleDegrees(forwardOf(sampler.poseAt(t).orientation), towards) < 1e-9);
    }
    // Past the end it looks on along the last direction: defined up to the last frame.
    const Pose last = sampler.poseAt(6.0);
    CHECK(std::isfinite(last.orientation.w));
    CHECK(angleDegrees(forwardOf(last.orientation),
                       sampler.poseAt(6.0).position - sampler.poseAt(6.0 - 1e-6).position) < 0.01);
}

TEST_CASE("follow banks by atan(F v^2 / (9.81 r)) on a circle, clamped to max_bank", "[follow]") {
    const double r = 20.0;
    for (bool anticlockwise : {true, false}) {
        CameraPath path = circlePath(r, 14.0, anticlockwise);
        for (double factor : {0.5, 1.0, 2.0}) {
            for (double maxBank : {45.0, 30.0}) {
                path.follow.bank = factor;
                path.follow.maxBankDegrees = maxBank;
                const PathSampler sampler(path, OrientationMode::Follow);
                const double v = sampler.pathLength() / 14.0;
                const double expected =
                    std::min(maxBank, degrees(std::atan(factor * v * v / (9.81 * r))));
                double worst = 0.0;
                for (int i = 0; i < 200; ++i) {
                    const double t = 14.0 * i / 200.0;
                    const Pose pose = sampler.poseAt(t);
                    Vec3 inward = Vec3(0, 2, 0) - pose.position;
                    inward.y = 0.0;
                    inward = glm::normalize(inward);
                    const Vec3 up = upOf(pose.orientation);
                    // Positive bank tilts the camera's up towards the inside of the turn.
                    const double bank = degrees(std::atan2(glm::dot(up, inward), up.y));
                    worst = std::max(worst, std::abs(bank - expected));
                    CHECK(std::abs(std::abs(sampler.bankDegrees(t)) - expected) < 0.1);
                }
                std::printf(
                    "bank on a circle r %g v %.4f F %g max %g (%s): expected %.4f deg, "
                    "worst error %.3g deg\n",
                    r, v, factor, maxBank, anticlockwise ? "one way" : "the other way", expected,
                    worst);
                CHECK(worst < 0.1);
            }
        }
    }
}

TEST_CASE("roll turns the camera's up towards its right", "[follow][roll]") {
    SECTION("look_at keys") {
        const PathLoadResult r = parse(yamlLines({"interpolation: {orientation: look-at}", "keys:",
                                                  "  - {time: 0, position: [0, 0, 0], "
                                                  "look_at: [0, 0, 5], roll: 30}",
                                                  "  - {time: 1, position: [1, 0, 0], "
                                                  "look_at: [1, 0, 5], roll: 30}"}));
        INFO(dump(r.diagnostics));
        REQUIRE_FALSE(hasErrors(r.diagnostics));
        for (OrientationMode mode : {OrientationMode::LookAt, OrientationMode::Squad}) {
            const Quat q = PathSampler(r.path, mode).poseAt(0.5).orientation;
            // Level right is +x, level up +y: rolled by 30, up leans to +x.
            CHECK(upOf(q).x == Approx(std::sin(radians(30))).margin(1e-12));
            CHECK(upOf(q).y == Approx(std::cos(radians(30))).margin(1e-12));
            CHECK(glm::length(forwardOf(q) - Vec3(0, 0, 1)) < 1e-12);
        }
    }
    SECTION("follow keys, interpolated by the position rule") {
        CameraPath path = followPath(
            {keyAt(0.0, Vec3(0, 0, 0)), keyAt(1.0, Vec3(0, 0, 1)), keyAt(2.0, Vec3(0, 0, 2))});
        path.keys[0].roll = 0.0;
        path.keys[1].roll = 20.0;
        path.keys[2].roll = 40.0;
        const PathSampler sampler(path, OrientationMode::Follow);
        for (double t : {0.0, 0.5, 1.0, 1.5, 2.0}) {
            const Vec3 up = upOf(sampler.poseAt(t).orientation);
            CHECK(degrees(std::atan2(up.x, up.y)) == Approx(20.0 * t).margin(1e-9));
        }
    }
}

TEST_CASE("a follow path's keys need no orientation, and follow ignores theirs", "[follow]") {
    const PathLoadResult r = parse(yamlLines(
        {"interpolation: {orientation: follow}", "keys:", "  - {time: 0, position: [0, 0, 0]}",
         "  - {time: 1, position: [0, 0, 4], "
         "quaternion: [0, 1, 0, 0], roll: 10}",
         "  - {time: 2, position: [3, 0, 8], up: [0, 1, 0]}"}));
    INFO(dump(r.diagnostics));
    REQUIRE_FALSE(hasErrors(r.diagnostics));
    CHECK_FALSE(r.path.keys[0].hasOrientation);
    CHECK(r.path.keys[1].hasOrientation);
    const Pose start = PathSampler(r.path, OrientationMode::Follow).poseAt(0.0);
    CHECK(forwardOf(start.orientation).z > 0.9);
    // Another mode needs every key's orientation: an error at key 0.
    const std::vector<Diagnostic> squad = checkPathForMode(r.path, OrientationMode::Squad);
    CHECK(flypath::test::hasDiagnostic(squad, Severity::Error, 3, 5, "has none"));
    CHECK_THROWS_AS(PathSampler(r.path, OrientationMode::Squad), InputError);
}

TEST_CASE("follow holds the last direction where the camera stops, and warns at the key",
          "[follow]") {
    const PathLoadResult r = parse(yamlLines(
        {"interpolation: {orientation: follow, position: linear}",
         "keys:", "  - {time: 0, position: [0, 0, 0]}", "  - {time: 1, position: [1, 0, 1]}",
         "  - {time: 2, position: [1, 0, 1]}", "  - {time: 3, position: [1, 0, 3]}"}));
    INFO(dump(r.diagnostics));
    REQUIRE_FALSE(hasErrors(r.diagnostics));
    REQUIRE_WARNING_AT(r, 5, 5, "follow holds the last direction");
    const PathSampler sampler(r.path, OrientationMode::Follow);
    const Vec3 before = glm::normalize(Vec3(1, 0, 1));
    for (double t : {1.0, 1.25, 1.5, 1.999})
        CHECK(angleDegrees(forwardOf(sampler.poseAt(t).orientation), before) < 1e-6);
    CHECK(angleDegrees(forwardOf(sampler.poseAt(2.5).orientation), Vec3(0, 0, 1)) < 1e-6);
}

TEST_CASE("a path that never moves is an error for follow", "[follow]") {
    const PathLoadResult r = parse(yamlLines({"interpolation: {orientation: follow}",
                                              "keys:", "  - {time: 0, position: [1, 2, 3]}",
                                              "  - {time: 1, position: [1, 2, 3]}"}));
    REQUIRE_ERROR_AT(r, 3, 5, "needs a camera that moves");
}

TEST_CASE("camera-motion fields out of range are errors at the field", "[follow][shake]") {
    const PathLoadResult r = parse(yamlLines({
        "interpolation: {orientation: follow}",                            // 1
        "follow: {look_ahead: -1, bank: -2, max_bank: 90}",                // 2
        "shake: {rotation: -1, position: -0.5, frequency: 0, seed: 1.5}",  // 3
        "keys:",                                                           // 4
        "  - {time: 0, position: [0, 0, 0], shake: 1.5}",                  // 5
        "  - {time: 1, position: [0, 0, 1], roll: x}",                     // 6
    }));
    REQUIRE_ERROR_AT(r, 2, 22, "'look_ahead' (seconds) must be between 0 and");
    REQUIRE_ERROR_AT(r, 2, 32, "'bank' must be at least 0");
    REQUIRE_ERROR_AT(r, 2, 46, "'max_bank' (degrees) must be between 0 and 90 (both excluded)");
    REQUIRE_ERROR_AT(r, 3, 19, "'rotation' (RMS degrees) must be between 0 and 180");
    REQUIRE_ERROR_AT(r, 3, 33, "'position' (RMS units) must be between 0 and");
    REQUIRE_ERROR_AT(r, 3, 50, "'frequency' (Hz) must be more than 0");
    REQUIRE_ERROR_AT(r, 3, 59, "'seed' must be a whole number");
    REQUIRE_ERROR_AT(r, 5, 43, "'shake' (a fade factor) must be between 0 and 1");
    REQUIRE_ERROR_AT(r, 6, 42, "'roll' (degrees)");
}

TEST_CASE("roll on a quaternion, euler or axis_angle key is an error at the field", "[roll]") {
    const PathLoadResult r = parse(yamlLines({
        "keys:",
        "  - {time: 0, position: [0, 0, 0], quaternion: [1, 0, 0, 0], roll: 5}",
        "  - {time: 1, position: [0, 0, 1], euler: {order: YXZ, degrees: [0, 0, 0]}, roll: 5}",
        "  - {time: 2, position: [0, 0, 2], axis_angle: {axis: [0, 1, 0], degrees: 0}, roll: 5}",
    }));
    REQUIRE_ERROR_AT(r, 2, 62, "'roll' is for look_at keys and orientation: follow");
    REQUIRE_ERROR_AT(r, 3, 77, "oriented by 'euler'");
    REQUIRE_ERROR_AT(r, 4, 79, "oriented by 'axis_angle'");
}

TEST_CASE("export keys every frame with follow's bank, roll and shake", "[follow][shake]") {
    const std::filesystem::path dir = test::freshOutputDir("follow_export");
    const std::filesystem::path file = dir / "turn.yaml";
    std::ofstream(file) << yamlLines({
        "fps: 24",
        "interpolation: {orientation: follow, speed: constant}",
        "follow: {look_ahead: 0.3, bank: 1.5, max_bank: 40}",
        "shake: {rotation: 1, position: 0.03, frequency: 3, seed: 9}",
        "keys:",
        "  - {time: 0, position: [0, 1, 0]}",
        "  - {time: 1, position: [4, 1, 1], roll: 10}",
        "  - {time: 2, position: [6, 1, 5], shake: 0.5}",
        "  - {time: 3, position: [6, 2, 10]}",
    });
    ExportOptions options;
    options.pathFile = file;
    options.output = dir / "turn.chan";
    options.format = ExportFormat::Chan;
    std::ostringstream out, err;
    REQUIRE(runExport(options, out, err) == 0);
    const CameraPath path = loadPathFileOrThrow(file);
    const std::vector<Pose> poses = sampleTrack(path, OrientationMode::Follow);
    std::istringstream chan(readWholeFile(options.output));
    std::size_t rows = 0;
    double worst = 0.0;
    double largestBank = 0.0;
    for (std::string line; std::getline(chan, line); ++rows) {
        std::istringstream row(line);
        int frame = 0;
        Vec3 t, r;
        row >> frame >> t.x >> t.y >> t.z >> r.x >> r.y >> r.z;
        REQUIRE(static_cast<std::size_t>(frame) < poses.size());
        const Pose& pose = poses[static_cast<std::size_t>(frame)];
        // Nuke's Y-up frame: z negated; R = Rz Ry Rx, the camera looking -Z with +Y up.
        const Quat rotation = quatFromAxisAngle(Vec3(0, 0, 1), radians(r.z)) *
                              quatFromAxisAngle(Vec3(0, 1, 0), radians(r.y)) *
                              quatFromAxisAngle(Vec3(1, 0, 0), radians(r.x));
        const auto yUp = [](const Vec3& v) { return Vec3(v.x, v.y, -v.z); };
        worst = std::max(
            {worst, glm::length(t - yUp(pose.position)),
             angleDegrees(rotate(rotation, Vec3(0, 1, 0)), yUp(upOf(pose.orientation))),
             angleDegrees(rotate(rotation, Vec3(0, 0, -1)), yUp(forwardOf(pose.orientation)))});
        largestBank =
            std::max(largestBank,
                     std::abs(PathSampler(path, OrientationMode::Follow).bankDegrees(pose.time)));
    }
    std::printf(
        "export: %zu chan rows against follow's sampled poses, worst %.3g (units or "
        "degrees); largest bank %.1f deg\n",
        rows, worst, largestBank);
    CHECK(rows == poses.size());
    CHECK(worst < 1e-9);
    CHECK(largestBank > 10.0);
}

TEST_CASE("the motion report carries follow's bank per frame and plots it", "[follow][report]") {
    CameraPath path = circlePath(20.0, 14.0, true);
    path.follow.bank = 1.0;
    const MotionReport report = measurePathMotion(path, {OrientationMode::Follow});
    REQUIRE(report.modes.size() == 1);
    REQUIRE(report.modes[0].bank.size() == report.times.size());
    const PathSampler sampler(path, OrientationMode::Follow);
    for (std::size_t i = 0; i < report.times.size(); i += 17)
        CHECK(report.modes[0].bank[i] == sampler.bankDegrees(report.times[i]));
    const PlotSpec bank = motionPlot(report, MotionQuantity::Bank);
    REQUIRE(bank.curves.size() == 1);
    CHECK(bank.curves[0].y == report.modes[0].bank);
    // Without a bank nothing is measured, and the plot has no curve.
    path.follow.bank = 0.0;
    CHECK(measurePathMotion(path, {OrientationMode::Follow}).modes[0].bank.empty());
}

TEST_CASE("follow stays finite where speed: constant gives a waiting segment no time", "[follow]") {
    CameraPath path =
        followPath({keyAt(0.0, Vec3(0, 0, 0)), keyAt(1.0, Vec3(1, 0, 1)), keyAt(2.0, Vec3(1, 0, 1)),
                    keyAt(3.0, Vec3(1, 0, 3)), keyAt(4.0, Vec3(1, 0, 3))});
    path.position = PositionMode::Linear;
    path.speed = SpeedMode::Constant;
    path.follow.bank = 1.0;
    const PathSampler sampler(path, OrientationMode::Follow);
    for (int i = 0; i <= 400; ++i) {
        const double t = 4.0 * i / 400.0;
        const Quat q = sampler.poseAt(t).orientation;
        const Vec3 w = sampler.angularVelocity(t);
        INFO("t = " << t);
        CHECK(std::isfinite(q.w + q.x + q.y + q.z));
        CHECK(std::isfinite(w.x + w.y + w.z));
    }
}
