#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "path/path_file.h"
#include "path/sampling.h"
#include "report/path_motion.h"

using namespace flypath;

namespace {

CameraPath validPath(const std::filesystem::path& file) {
    const PathLoadResult loaded = loadPathFile(file);
    REQUIRE_FALSE(hasErrors(loaded.diagnostics));
    return loaded.path;
}

/// paths/gimbal.yaml: pitch 60 to pitch 120 over the nadir, written
/// canonically as YXZ (0, 60, 0) and (180, 60, 180).
CameraPath gimbalPath() {
    return validPath(std::filesystem::path(FLYPATH_SOURCE_DIR) / "paths" / "gimbal.yaml");
}

}  // namespace

TEST_CASE("on the gimbal path the summary shows euler faster than squad", "[report]") {
    const CameraPath path = gimbalPath();
    const MotionReport report =
        measurePathMotion(path, {OrientationMode::Squad, OrientationMode::Euler});
    REQUIRE(report.frames.size() == static_cast<std::size_t>(frameCount(path)));
    CHECK(report.keyTimes.size() == path.keys.size());
    const auto summary = summarize(report);
    REQUIRE(summary.size() == 2);
    CHECK(summary[0].name == "squad");
    CHECK(summary[1].name == "euler");
    CHECK(summary[1].peakSpeed > summary[0].peakSpeed);
    CHECK(summary[1].totalRotation > summary[0].totalRotation);
    CHECK(summary[1].maxDeviation > 10.0);
    CHECK(summary[0].maxDeviation == 0.0);
}

TEST_CASE("the path report follows the sampler's poses", "[report]") {
    const CameraPath path = gimbalPath();
    const MotionReport report =
        measurePathMotion(path, {OrientationMode::Squad, OrientationMode::Slerp});
    const auto poses = sampleTrack(path, OrientationMode::Slerp);
    REQUIRE(poses.size() == report.times.size());
    for (std::size_t i = 0; i < poses.size(); ++i)
        CHECK(report.times[i] == poses[i].time);
    // Two keys: squad and slerp coincide, so the deviation is (nearly) zero.
    for (double d : report.modes[1].deviation)
        CHECK(d == Approx(0.0).margin(1e-6));
}

namespace {

/// tests/data/golden/corner.yaml: a pan of 60 degrees in 1 s, then a tilt of
/// 50 degrees in 1 s, keys evenly spaced; frame 24 falls on the middle key.
CameraPath cornerPath() {
    return validPath(std::filesystem::path(FLYPATH_TEST_DATA_DIR) / "golden" / "corner.yaml");
}

}  // namespace

TEST_CASE("a velocity jump at a key is reported as a jump, not as an acceleration",
          "[report][acceleration]") {
    const CameraPath path = cornerPath();
    const MotionReport report =
        measurePathMotion(path, {OrientationMode::Squad, OrientationMode::Slerp});
    const ModeMotion& squad = report.modes[0];
    const ModeMotion& slerp = report.modes[1];
    // slerp turns at 60 deg/s about +y, then at 50 deg/s about the camera's
    // right axis, perpendicular: the velocity jumps by sqrt(60^2 + 50^2).
    REQUIRE(slerp.velocityJumps.size() == 1);
    const VelocityJump& jump = slerp.velocityJumps[0];
    CHECK(jump.key == 1);
    CHECK(jump.time == Approx(1.0));
    CHECK(jump.speedBefore == Approx(60.0).epsilon(1e-6));
    CHECK(jump.speedAfter == Approx(50.0).epsilon(1e-6));
    CHECK(jump.jump == Approx(std::sqrt(60.0 * 60.0 + 50.0 * 50.0)).epsilon(1e-6));
    // squad is C1 at evenly spaced keys.
    CHECK(squad.velocityJumps.empty());
    // Within its segments slerp turns at a constant rate, also at frame 24 on
    // the key: a difference across the key read 78.1 / (2 * 1e-3) = 39,000 deg/s^2.
    REQUIRE(report.times[24] == Approx(1.0));
    const double slerpPeak =
        *std::max_element(slerp.angularAcceleration.begin(), slerp.angularAcceleration.end());
    CHECK(slerpPeak < 1e-3);
    const auto summary = summarize(report);
    const std::string table = formatSummaryTable(summary);
    CHECK_THAT(table, Catch::Contains("largest velocity jump") &&
                          Catch::Contains("78.10 at key 1") && Catch::Contains("none"));
}

TEST_CASE("the acceleration at a key is the segment's, under speed: constant too",
          "[report][acceleration]") {
    CameraPath path = cornerPath();
    path.keys[1].position = {1, 1.7, -4};  // the camera moves, so constant speed has a curve
    path.keys[2].position = {2, 1.7, -3};
    path.speed = SpeedMode::Constant;
    const MotionReport report = measurePathMotion(path, {OrientationMode::Slerp});
    REQUIRE(report.modes[0].velocityJumps.size() == 1);
    // Constant speed along a curve changes the turn rate smoothly inside
    // segments; nothing near the key's spike of ~jump / 2e-4 s.
    const double peak = *std::max_element(report.modes[0].angularAcceleration.begin(),
                                          report.modes[0].angularAcceleration.end());
    CHECK(peak < 20.0 * report.modes[0].velocityJumps[0].jump);
}
