// The limits a path file is held to (PathLimits in path/camera_path.h): frame
// counts that fit memory, image sizes POV-Ray can count, key times and
// coordinates whose arithmetic stays finite. Each case once passed `check`
// and then failed later (bad_alloc, "-2147483647 frames", nan in `sample`).

#include <catch2/catch.hpp>

#include <cmath>

#include "path/path_file.h"
#include "path/sampling.h"
#include "path_test_support.h"

using namespace flypath;
using flypath::test::countOf;
using flypath::test::dump;
using flypath::test::parse;
using flypath::test::yamlLines;

namespace {

/// A two-key path: `head` (whole lines) first, then `keys:` and keys at `t0`
/// and `t1`, the times at column 12 (lines 2 and 3 with no head).
std::string twoKeys(const std::string& head, const char* t0, const char* t1,
                    const char* position1 = "[1, 0, 0]") {
    return head + "keys:\n  - {time: " + t0 +
           ", position: [0, 0, 0], quaternion: [1, 0, 0, 0]}\n  - {time: " + t1 +
           ", position: " + position1 + ", quaternion: [1, 0, 0, 0]}\n";
}

}  // namespace

TEST_CASE("a path has at most PathLimits::maxFrames frames", "[yaml]") {
    // fps 1e9 was std::bad_alloc (exit 5); 1e9 seconds made check print
    // "-2147483647 frames". Both are errors at the last key's time now.
    const PathLoadResult fast = parse(twoKeys("fps: 1e9\n", "0", "1"));
    REQUIRE_ERROR_AT(fast, 4, 12, "makes the path 1000000001 frames long at 1000000000 fps");
    REQUIRE_ERROR_AT(fast, 4, 12, "a path has at most 10000000 frames");
    const PathLoadResult longPath = parse(twoKeys("", "0", "1e9"));
    REQUIRE_ERROR_AT(longPath, 3, 12, "makes the path 24000000001 frames long at 24 fps");

    // Exactly the limit is valid.
    const PathLoadResult atLimit = parse(twoKeys("fps: 1\n", "0", "9999999"));
    INFO(dump(atLimit.diagnostics));
    REQUIRE(countOf(atLimit.diagnostics, Severity::Error) == 0);
    CHECK(frameCount(atLimit.path) == PathLimits::maxFrames);
    const PathLoadResult overLimit = parse(twoKeys("fps: 1\n", "0", "10000000"));
    REQUIRE_ERROR_AT(overLimit, 4, 12, "makes the path 10000001 frames long at 1 fps");
}

TEST_CASE("an image has at most 2147483647 pixels, POV-Ray's int", "[yaml]") {
    // 100000x100000 overflowed inside povray: the frame ran until the timeout.
    const PathLoadResult huge = parse(twoKeys("size: [100000, 100000]\n", "0", "1"));
    REQUIRE_ERROR_AT(huge, 1, 7, "'size' 100000x100000 is 10000000000 pixels");
    const PathLoadResult large = parse(twoKeys("size: [50000, 40000]\n", "0", "1"));
    INFO(dump(large.diagnostics));
    CHECK(countOf(large.diagnostics, Severity::Error) == 0);
    CHECK(large.path.width == 50000);
}

TEST_CASE("keys are at least PathLimits::minKeySpacing apart", "[yaml]") {
    // Keys 1e-300 s apart passed as "valid, no warnings" and sampled to nan.
    const PathLoadResult close = parse(twoKeys("", "0", "1e-300"));
    REQUIRE_ERROR_AT(close, 3, 12,
                     "key 1: time 1e-300 is only 1e-300 s after key 0's time 0 (line 2); keys "
                     "must be at least 1e-06 s apart");
    // A frame key converts at fps: frames 0 and 1 at 1e7 fps are 1e-7 s apart.
    const PathLoadResult frames = parse(yamlLines({
        "fps: 1e7",
        "keys:",
        "  - {frame: 0, position: [0, 0, 0], quaternion: [1, 0, 0, 0]}",
        "  - {frame: 1, position: [1, 0, 0], quaternion: [1, 0, 0, 0]}",
    }));
    REQUIRE_ERROR_AT(frames, 4, 13, "keys must be at least 1e-06 s apart");

    const PathLoadResult spaced = parse(twoKeys("", "0", "1e-6"));
    INFO(dump(spaced.diagnostics));
    CHECK(countOf(spaced.diagnostics, Severity::Error) == 0);
}

TEST_CASE("key times and coordinates stay within their limits", "[yaml]") {
    const PathLoadResult late = parse(twoKeys("", "0", "1e10"));
    REQUIRE_ERROR_AT(late, 3, 12, "key 1: time 1e10 is beyond the largest key time");
    const PathLoadResult early = parse(twoKeys("fps: 1e-300\n", "-1e10", "0"));
    REQUIRE_ERROR_AT(early, 3, 12, "key 0: time -1e10 is beyond the largest key time");

    // Positions of 1e308 sampled to nan and emitted `matrix <-nan, ...>`.
    const PathLoadResult far = parse(twoKeys("", "0", "1", "[1e308, 0, 0]"));
    REQUIRE_ERROR_AT(far, 3, 26,
                     "'position': 1e308 is beyond the largest coordinate a path may use");
    const PathLoadResult target = parse(yamlLines({
        "keys:",
        "  - {time: 0, position: [0, 0, 0], look_at: [0, 0, 1], up: [0, -2e9, 0]}",
        "  - {time: 1, position: [1, 0, 0], look_at: [0, 0, -1e10]}",
        "  - {time: 2, position: [2, 0, 0], axis_angle: {axis: [1e12, 0, 0], degrees: 5}}",
    }));
    REQUIRE_ERROR_AT(target, 2, 64, "'up': -2e9 is beyond");
    REQUIRE_ERROR_AT(target, 3, 52, "'look_at': -1e10 is beyond");
    REQUIRE_ERROR_AT(target, 4, 56, "'axis': 1e12 is beyond");
}

TEST_CASE("a path within every limit samples to finite numbers", "[yaml]") {
    // The extremes together: the largest coordinates, the closest keys, the
    // largest times. Every mode's every sample must be finite.
    const PathLoadResult r = parse(yamlLines({
        "fps: 1e6",
        "keys:",
        "  - {time: 999999999.99998, position: [-1e9, 1e9, -1e9], quaternion: [1, 0, 0, 0]}",
        "  - {time: 999999999.99999, position: [1e9, 1e9, 1e9], quaternion: [0, 1, 0, 0]}",
        "  - {time: 1e9, position: [1e9, -1e9, 1e9], euler: {order: XYZ, degrees: "
        "[1e6, -1e6, 3]}}",
    }));
    INFO(dump(r.diagnostics));
    REQUIRE(countOf(r.diagnostics, Severity::Error) == 0);
    for (const OrientationMode mode :
         {OrientationMode::Squad, OrientationMode::SquadTimed, OrientationMode::Slerp,
          OrientationMode::Nlerp, OrientationMode::Euler}) {
        for (const Pose& pose : sampleTrack(r.path, mode)) {
            INFO("mode " << toString(mode));
            REQUIRE(std::isfinite(pose.position.x + pose.position.y + pose.position.z));
            REQUIRE(std::isfinite(pose.orientation.w + pose.orientation.x + pose.orientation.y +
                                  pose.orientation.z));
            REQUIRE(std::isfinite(pose.fov));
        }
    }
}

TEST_CASE("the segment 'closed: append' adds is held to the same limits as any key", "[yaml]") {
    // closing_time 1e-300 once reached sampling as two keys at one time
    // (exit 70, "internal error: key times must be strictly increasing");
    // 1e300 passed check with a 1e300-second segment.
    const PathLoadResult tiny =
        parse(twoKeys("closed: append\nclosing_time: 1e-300\n", "0", "1", "[1, 0, 0]"));
    REQUIRE_ERROR_AT(tiny, 2, 15, "'closing_time' 1e-300 is too short");
    const PathLoadResult huge =
        parse(twoKeys("closed: append\nclosing_time: 1e300\n", "0", "1", "[1, 0, 0]"));
    REQUIRE_ERROR_AT(huge, 2, 15, "beyond the largest time a path may use");
    const PathLoadResult slow =
        parse(twoKeys("fps: 1000\nclosed: append\nclosing_time: 1e5\n", "0", "1", "[1, 0, 0]"));
    REQUIRE_ERROR_AT(slow, 3, 15, "makes the path 100001001 frames long");
    REQUIRE_ERROR_AT(slow, 3, 15, "a path has at most 10000000 frames");
}
