// Path-file side of issue 10's modes: tcb key fields, closed paths, orbit.yaml's seam.

#include <catch2/catch.hpp>

#include <filesystem>

#include "path/position_curve.h"
#include "path/sampling.h"
#include "path_test_support.h"

using namespace flypath;
using flypath::test::parse;
using flypath::test::yamlLines;
using Side = OrientationTrack::Side;

TEST_CASE("tcb key fields: range, and only under a tcb mode", "[yaml][tcb]") {
    const PathLoadResult bad = parse(yamlLines({
        "interpolation: {orientation: tcb}",
        "keys:",
        "  - {time: 0, position: [0, 0, 0], quaternion: [1, 0, 0, 0]}",
        "  - {time: 1, position: [1, 0, 0], quaternion: [1, 0, 0, 0], tension: 1.5, bias: -2}",
        "  - {time: 2, position: [2, 0, 0], quaternion: [1, 0, 0, 0], continuity: x}",
    }));
    REQUIRE_ERROR_AT(bad, 4, 71, "'tension' must be between -1 and 1, got 1.5");
    REQUIRE_ERROR_AT(bad, 4, 82, "'bias' must be between -1 and 1, got -2");
    REQUIRE_ERROR_AT(bad, 5, 74, "'continuity' must be a number");

    const PathLoadResult unused = parse(yamlLines({
        "interpolation: {orientation: squad}",
        "keys:",
        "  - {time: 0, position: [0, 0, 0], quaternion: [1, 0, 0, 0]}",
        "  - {time: 1, position: [1, 0, 0], quaternion: [1, 0, 0, 0], bias: 0.5}",
    }));
    REQUIRE_ERROR_AT(unused, 4, 62, "'bias' shapes only the tcb modes");

    const PathLoadResult good = parse(yamlLines({
        "interpolation: {position: tcb}",
        "keys:",
        "  - {time: 0, position: [0, 0, 0], quaternion: [1, 0, 0, 0]}",
        "  - {time: 1, position: [1, 1, 0], quaternion: [1, 0, 0, 0], tension: 1}",
        "  - {time: 2, position: [2, 0, 0], quaternion: [1, 0, 0, 0], continuity: -0.5}",
    }));
    INFO(flypath::test::dump(good.diagnostics));
    REQUIRE_FALSE(hasErrors(good.diagnostics));
    CHECK(good.path.keys[1].tcb.tension == 1.0);
    CHECK(good.path.keys[2].tcb.continuity == -0.5);
    // Tension 1 stops the camera at key 1; catmull-rom does not.
    const PathCurves tcb(good.path);
    CHECK(glm::length(tcb.velocity(1.0)) < 1e-12);
    CameraPath catmull = good.path;
    catmull.position = PositionMode::CatmullRom;
    CHECK(glm::length(PathCurves(catmull).velocity(1.0)) > 0.5);
    // With all parameters 0, tcb positions are catmull-rom's.
    CameraPath zero = good.path;
    for (Keyframe& k : zero.keys)
        k.tcb = {};
    const PathCurves a(zero);
    zero.position = PositionMode::CatmullRom;
    const PathCurves b(zero);
    for (double t = 0.0; t <= 2.0; t += 0.05)
        CHECK(glm::distance(a.position(t), b.position(t)) < 1e-12);
}

TEST_CASE("closed: true needs matching ends, append adds the closing segment", "[yaml][closed]") {
    const char* keys[] = {
        "keys:",
        "  - {time: 0, position: [0, 0, 0], euler: {order: YXZ, degrees: [0, 0, 0]}}",
        "  - {time: 1, position: [4, 0, 0], euler: {order: YXZ, degrees: [90, 0, 0]}}",
        "  - {time: 2, position: [4, 0, 4], euler: {order: YXZ, degrees: [180, 0, 0]}}",
    };
    const std::string body = yamlLines({keys[0], keys[1], keys[2], keys[3]});
    const PathLoadResult mismatch = parse("closed: true\n" + body);
    REQUIRE_ERROR_AT(mismatch, 1, 9, "closed: true needs the last key to repeat the first");
    REQUIRE_ERROR_AT(mismatch, 1, 9, "position by 5.65");
    REQUIRE_ERROR_AT(mismatch, 1, 9, "orientation by 180 degrees");

    const PathLoadResult appended = parse("closed: append\nclosing_time: 0.5\n" + body);
    INFO(flypath::test::dump(appended.diagnostics));
    REQUIRE_FALSE(hasErrors(appended.diagnostics));
    REQUIRE(appended.path.keys.size() == 4);
    CHECK(appended.path.keys.back().time == 2.5);
    CHECK(appended.path.keys.back().position == appended.path.keys.front().position);
    CHECK(appended.path.closed);

    const PathLoadResult mean = parse("closed: append\n" + body);
    REQUIRE_FALSE(hasErrors(mean.diagnostics));
    CHECK(mean.path.keys.back().time == 3.0);  // the mean interval, 1 s

    const PathLoadResult stray = parse("closing_time: 2\n" + body);
    REQUIRE_ERROR_AT(stray, 1, 1, "this path has no 'closed: append'");
    const PathLoadResult word = parse("closed: maybe\n" + body);
    REQUIRE_ERROR_AT(word, 1, 9, "'closed' must be true, false or append");
}

TEST_CASE("paths/orbit.yaml is a seamless loop", "[closed][sampling]") {
    const PathLoadResult loaded =
        loadPathFile(std::filesystem::path(FLYPATH_SOURCE_DIR) / "paths" / "orbit.yaml");
    INFO(flypath::test::dump(loaded.diagnostics));
    REQUIRE_FALSE(hasErrors(loaded.diagnostics));
    REQUIRE(loaded.path.closed);
    const double t0 = loaded.path.keys.front().time, t1 = loaded.path.keys.back().time;
    const PathCurves curves(loaded.path);
    const Vec3 leaving = curves.velocity(t0), arriving = curves.velocity(t1);
    INFO("position velocity " << glm::length(leaving) << " / " << glm::length(arriving));
    CHECK(glm::distance(leaving, arriving) <= 1e-3 * glm::length(leaving));
    for (OrientationMode mode :
         {OrientationMode::Squad, OrientationMode::SquadTimed, OrientationMode::Spline,
          OrientationMode::Tcb, OrientationMode::LookAt}) {
        const PathSampler sampler(loaded.path, mode);
        const Vec3 w0 = sampler.angularVelocity(t0, Side::After);
        const Vec3 w1 = sampler.angularVelocity(t1, Side::Before);
        INFO(toString(mode) << ": " << degrees(glm::length(w0)) << " / " << degrees(glm::length(w1))
                            << " deg/s");
        CHECK(glm::length(w0) > 0.1);
        CHECK(glm::distance(w0, w1) <= 1e-3 * glm::length(w0));
    }
    // Open, the same keys do not join smoothly (so the checks above can fail).
    CameraPath open = loaded.path;
    open.closed = false;
    const PathCurves openCurves(open);
    CHECK(glm::distance(openCurves.velocity(t0), openCurves.velocity(t1)) >
          0.1 * glm::length(openCurves.velocity(t0)));
}

TEST_CASE("a closed path's frames stop short of the seam, so a loop shows it once",
          "[closed][sampling]") {
    const PathLoadResult loaded =
        loadPathFile(std::filesystem::path(FLYPATH_SOURCE_DIR) / "paths" / "orbit.yaml");
    REQUIRE_FALSE(hasErrors(loaded.diagnostics));
    // 8 s at 24 fps: frames 0 .. 191; frame 192 would be frame 0's pose again.
    CHECK(frameCount(loaded.path) == 192);
    const std::vector<Pose> poses = sampleTrack(loaded.path, OrientationMode::Squad);
    REQUIRE(poses.size() == 192);
    // The step from the last frame round to the first is one ordinary frame step.
    const auto step = [](const Pose& a, const Pose& b) {
        return glm::distance(a.position, b.position);
    };
    CHECK(step(poses.back(), poses.front()) == Approx(step(poses[0], poses[1])).epsilon(1e-3));
    CameraPath open = loaded.path;
    open.closed = false;
    CHECK(frameCount(open) == 193);
}
