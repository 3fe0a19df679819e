#include <catch2/catch.hpp>

#include <filesystem>

#include "path/path_file.h"
#include "path/sampling.h"
#include "report/path_motion.h"

using namespace flypath;

namespace {

/// paths/gimbal.yaml: pitch 60 to pitch 120 over the nadir, written
/// canonically as YXZ (0, 60, 0) and (180, 60, 180).
CameraPath gimbalPath() {
    const PathLoadResult loaded =
        loadPathFile(std::filesystem::path(FLYPATH_SOURCE_DIR) / "paths" / "gimbal.yaml");
    REQUIRE_FALSE(hasErrors(loaded.diagnostics));
    return loaded.path;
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
