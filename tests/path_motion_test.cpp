#include <catch2/catch.hpp>

#include <filesystem>

#include "path/path_file.h"
#include "path/sampling.h"
#include "report/path_motion.h"

using namespace flypath;

namespace {

// The gimbal path's keys (paths/gimbal.yaml): pitch 60 to pitch 120 over the
// top, the second key written canonically as (180, 60, 180).
const char* const kInlineGimbal = R"(fps: 24
size: [64, 48]
interpolation:
  orientation: squad
  euler_order: YXZ
keys:
  - time: 0
    position: [0, 3.2, 0]
    euler: {order: YXZ, degrees: [0, 60, 0]}
  - time: 2
    position: [0, 3.2, 0]
    euler: {order: YXZ, degrees: [180, 60, 180]}
)";

CameraPath gimbalPath() {
    const std::filesystem::path shipped = std::filesystem::path(FLYPATH_SOURCE_DIR) / "paths" /
                                          "gimbal.yaml";
    PathLoadResult loaded = std::filesystem::exists(shipped)
                                ? loadPathFile(shipped)
                                : parsePathText(kInlineGimbal, "gimbal-inline.yaml");
    INFO((std::filesystem::exists(shipped) ? "paths/gimbal.yaml" : "inline gimbal path"));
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
    for (std::size_t i = 0; i < poses.size(); ++i) CHECK(report.times[i] == poses[i].time);
    // Two keys: squad and slerp coincide, so the deviation is (nearly) zero.
    for (double d : report.modes[1].deviation) CHECK(d == Approx(0.0).margin(1e-6));
}
