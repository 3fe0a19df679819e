// `speed: constant` with `accelerate` and `decelerate` (issue 23): smoothstep ramps from
// and to rest, a cruise at v_c = L / (T - (accelerate + decelerate) / 2), the same length
// and duration; the fields' errors at their line and column.

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "path/sampling.h"
#include "path/speed_ramps.h"
#include "path_test_support.h"

using namespace flypath;
using flypath::test::dump;
using flypath::test::parse;
using flypath::test::yamlLines;

namespace {

/// Five keys over 8 s, unevenly spaced in time and distance; `ramps` is the
/// interpolation's ramp fields ("" for none).
std::string rampedPath(const std::string& ramps) {
    const std::string head = "interpolation: {orientation: squad, speed: constant" + ramps + "}";
    return yamlLines({"fps: 25", head.c_str(), "keys:", "  - time: 0", "    position: [0, 0, 0]",
                      "    quaternion: [1, 0, 0, 0]", "  - time: 1", "    position: [3, 1, 0]",
                      "    euler: {order: YXZ, degrees: [30, 0, 0]}", "  - time: 4",
                      "    position: [5, 1, 6]", "    euler: {order: YXZ, degrees: [80, 10, 0]}",
                      "  - time: 5", "    position: [9, 0, 7]",
                      "    euler: {order: YXZ, degrees: [120, 0, 5]}", "  - time: 8",
                      "    position: [12, 2, 3]", "    euler: {order: YXZ, degrees: [160, 0, 0]}"});
}

CameraPath loaded(const std::string& text) {
    PathLoadResult r = parse(text);
    INFO(dump(r.diagnostics));
    REQUIRE_FALSE(hasErrors(r.diagnostics));
    return r.path;
}

}  // namespace

TEST_CASE("speed ramps start and end at rest and cruise at v_c", "[speed-ramps]") {
    const CameraPath flat = loaded(rampedPath(""));
    const CameraPath path = loaded(rampedPath(", accelerate: 1.5, decelerate: 2"));
    const PathSampler even(flat, OrientationMode::Squad);
    const PathSampler s(path, OrientationMode::Squad);
    const double length = s.pathLength();
    const double vc = length / (8.0 - (1.5 + 2.0) / 2.0);
    CHECK(cruiseSpeed(length, 8.0, path.ramps) == Approx(vc).epsilon(1e-15));

    // Rest at both ends, in the chain rule and in the poses themselves.
    const double h = 1e-4;
    const double startSpeed = glm::length(s.poseAt(h).position - s.poseAt(0).position) / h;
    const double endSpeed = glm::length(s.poseAt(8).position - s.poseAt(8 - h).position) / h;
    CHECK(glm::length(s.velocity(0.0)) == 0.0);
    CHECK(glm::length(s.velocity(8.0)) == 0.0);
    CHECK(glm::length(s.angularVelocity(0.0)) == 0.0);
    CHECK(startSpeed < 1e-6 * vc);
    CHECK(endSpeed < 1e-6 * vc);

    // The cruise: central differences of the poses between the ramps.
    double worstCruise = 0.0;
    for (int i = 0; i <= 2000; ++i) {
        const double t = 1.5 + 1e-3 + (8.0 - 2.0 - 1.5 - 2e-3) * i / 2000.0;
        const double v =
            glm::length(s.poseAt(t + 1e-5).position - s.poseAt(t - 1e-5).position) / 2e-5;
        worstCruise = std::max(worstCruise, std::abs(v / vc - 1.0));
    }
    // The ramps: the speed is v_c times smoothstep of the ramp's fraction.
    double worstRamp = 0.0;
    for (int i = 1; i < 200; ++i) {
        const double x = i / 200.0;
        const double smooth = vc * x * x * (3 - 2 * x);
        const double up = 1.5 * x;
        const double down = 8.0 - 2.0 * x;
        const double vUp =
            glm::length(s.poseAt(up + 1e-6).position - s.poseAt(up - 1e-6).position) / 2e-6;
        const double vDown =
            glm::length(s.poseAt(down + 1e-6).position - s.poseAt(down - 1e-6).position) / 2e-6;
        worstRamp =
            std::max({worstRamp, std::abs(vUp - smooth) / vc, std::abs(vDown - smooth) / vc});
    }
    // Length and duration: what the poses cover, summed over fine steps.
    double covered = 0.0;
    for (int i = 0; i < 80000; ++i)
        covered += glm::length(s.poseAt((i + 1) * 1e-4).position - s.poseAt(i * 1e-4).position);
    const std::vector<double> keys = s.keyTimes();
    std::printf(
        "ramps 1.5 s + 2 s over 8 s: L = %.9g (flat %.9g), v_c = %.9g; speed at start "
        "%.3g, at end %.3g units/s; cruise within %.3g of v_c; ramps within %.3g of "
        "smoothstep (of v_c); covered %.9g; key times %.9g .. %.9g; frames %d\n",
        length, even.pathLength(), vc, startSpeed, endSpeed, worstCruise, worstRamp, covered,
        keys.front(), keys.back(), s.frameCount());
    CHECK(worstCruise < 1e-3);
    CHECK(worstRamp < 1e-3);
    CHECK(length == even.pathLength());
    CHECK(std::abs(covered / length - 1.0) < 1e-6);
    CHECK(keys.front() == 0.0);
    CHECK(keys.back() == 8.0);
    CHECK(s.frameCount() == even.frameCount());
    CHECK(s.poseAt(8.0).position == Vec3(12, 2, 3));
    // Keys are reached in order, later than without ramps at the start.
    for (std::size_t i = 1; i < keys.size(); ++i)
        CHECK(keys[i] > keys[i - 1]);
    CHECK(keys[1] > even.keyTimes()[1]);
}

TEST_CASE("orientation and fov follow the ramped time", "[speed-ramps]") {
    const CameraPath path = loaded(rampedPath(", accelerate: 2, decelerate: 2"));
    const PathSampler s(path, OrientationMode::Squad);
    CameraPath keyed = path;
    keyed.speed = SpeedMode::Keyed;
    const PathSampler k(keyed, OrientationMode::Squad);
    for (int f = 0; f < s.frameCount(); ++f) {
        const Pose p = s.pose(f);
        const Pose q = k.poseAt(s.curveTime(p.time));
        REQUIRE(p.position == q.position);
        REQUIRE(p.orientation == q.orientation);
        REQUIRE(p.fov == q.fov);
    }
}

TEST_CASE("ramps that fill the whole path leave no cruise", "[speed-ramps]") {
    const SpeedProfile p(0.0, 4.0, 10.0, SpeedRamps{1.0, 3.0});
    CHECK(p.cruiseSpeed() == Approx(5.0));
    CHECK(p.distanceAt(4.0) == Approx(10.0));
    CHECK(p.distanceAt(1.0) == Approx(2.5));
    CHECK(p.speedAt(1.0) == Approx(5.0));
    for (double s : {0.0, 0.1, 2.5, 7.0, 9.99, 10.0})
        CHECK(p.distanceAt(p.timeAtDistance(s)) == Approx(s).margin(1e-12));
}

TEST_CASE("speed ramp errors are at the field", "[speed-ramps][yaml]") {
    const auto withRamps = [](const char* line) {
        return parse(
            yamlLines({"interpolation:", "  speed: constant", line, "keys:", "  - time: 0",
                       "    position: [0, 0, 0]", "    quaternion: [1, 0, 0, 0]", "  - time: 2",
                       "    position: [1, 0, 0]", "    quaternion: [1, 0, 0, 0]"}));
    };
    REQUIRE_ERROR_AT(withRamps("  accelerate: -1"), 3, 15, "0 or more seconds");
    REQUIRE_ERROR_AT(withRamps("  decelerate: soon"), 3, 15, "'decelerate'");
    REQUIRE_ERROR_AT(withRamps("  accelerate: 1.5\n  decelerate: 1"), 4, 15,
                     "longer than the path's 2 s");
    REQUIRE_FALSE(hasErrors(withRamps("  accelerate: 1\n  decelerate: 1").diagnostics));
    const PathLoadResult keyed =
        parse(yamlLines({"interpolation:", "  accelerate: 1", "keys:", "  - time: 0",
                         "    position: [0, 0, 0]", "    quaternion: [1, 0, 0, 0]", "  - time: 2",
                         "    position: [1, 0, 0]", "    quaternion: [1, 0, 0, 0]"}));
    REQUIRE_ERROR_AT(keyed, 2, 3, "ramps only speed: constant");
}
