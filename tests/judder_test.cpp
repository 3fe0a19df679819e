// Judder before rendering (issue 24): the on-screen speed at the picture's centre of a
// distant object, per segment, against the rule of thumb of a frame width in 7 s at 24 fps.

#include <catch2/catch.hpp>

#include <sstream>
#include <string>

#include "path/judder.h"
#include "path/sampling.h"
#include "path_test_support.h"

using namespace flypath;

namespace {

/// Two or three keys at `fps`, the camera turning by `degrees` about `axis` per segment of
/// `seconds`, under slerp (a constant rate within each segment), with horizontal fov `fov`.
CameraPath turningPath(const std::string& axis, double degrees, double seconds, double fov,
                       double fps = 24.0, int segments = 1) {
    std::string text = "fps: " + std::to_string(fps) + "\nsize: [320, 240]\n" +
                       "interpolation: {orientation: slerp}\nkeys:\n";
    for (int k = 0; k <= segments; ++k) {
        text += "  - time: " + std::to_string(k * seconds) + "\n    position: [0, 0, 0]\n" +
                "    axis_angle: {axis: " + axis + ", degrees: " + std::to_string(k * degrees) +
                "}\n    fov: " + std::to_string(fov) + "\n";
    }
    return test::loadValid(text);
}

}  // namespace

TEST_CASE("judder: a pan's on-screen speed is its angular speed over the fov", "[judder]") {
    // 90 degrees in 2 s about +y: 45 deg/s over a 60-degree fov is 0.75 widths/s, and at
    // 320 px and 24 fps 0.75 * 320 / 24 = 10 px a frame.
    const CameraPath path = turningPath("[0, 1, 0]", 90.0, 2.0, 60.0);
    const PathJudder judder = measureJudder(PathSampler(path, OrientationMode::Slerp));
    REQUIRE(judder.segments.size() == 1);
    CHECK(judder.segments[0].peakWidthsPerSecond == Approx(0.75).epsilon(1e-6));
    CHECK(judder.pixelsPerFrame(judder.segments[0].peakWidthsPerSecond) ==
          Approx(10.0).epsilon(1e-6));
    CHECK(judder.limitWidthsPerSecond == Approx(1.0 / 7.0).epsilon(1e-12));
    // A narrower lens makes the same turn twice as fast on screen.
    const CameraPath narrow = turningPath("[0, 1, 0]", 90.0, 2.0, 30.0);
    CHECK(measureJudder(PathSampler(narrow, OrientationMode::Slerp)).peakWidthsPerSecond() ==
          Approx(1.5).epsilon(1e-6));
}

TEST_CASE("judder: a roll about the view axis moves nothing at the centre", "[judder]") {
    const CameraPath roll = turningPath("[0, 0, 1]", 90.0, 1.0, 60.0);
    const PathJudder judder = measureJudder(PathSampler(roll, OrientationMode::Slerp));
    CHECK(judder.peakWidthsPerSecond() == Approx(0.0).margin(1e-9));
    CHECK(judderWarnings(roll, judder).empty());
}

TEST_CASE("judder: the limit keeps the rule's jump per frame at every fps", "[judder]") {
    CHECK(judderLimitWidthsPerSecond(24.0) == Approx(1.0 / 7.0).epsilon(1e-12));
    CHECK(judderLimitWidthsPerSecond(48.0) == Approx(2.0 / 7.0).epsilon(1e-12));
    // 1/168 of 320 px is 1.90 px a frame, whatever the rate.
    const CameraPath at60 = turningPath("[0, 1, 0]", 1.0, 1.0, 60.0, 60.0);
    const PathJudder judder = measureJudder(PathSampler(at60, OrientationMode::Slerp));
    CHECK(judder.pixelsPerFrame(judder.limitWidthsPerSecond) == Approx(320.0 / 168.0));
}

TEST_CASE("judder: one warning per run of fast segments, at its first key", "[judder]") {
    // Three segments at 60 deg/s (1 width/s): one run, one warning at key 0's line.
    const CameraPath fast = turningPath("[0, 1, 0]", 60.0, 1.0, 60.0, 24.0, 3);
    const PathJudder judder = measureJudder(PathSampler(fast, OrientationMode::Slerp));
    const std::vector<Diagnostic> warnings = judderWarnings(fast, judder);
    REQUIRE(warnings.size() == 1);
    CHECK(warnings[0].severity == Severity::Warning);
    CHECK(warnings[0].where.line == fast.keys[0].where.line);
    CHECK_THAT(warnings[0].message,
               Catch::Contains("key 0 (line 5) to key 3 (line 17) under slerp") &&
                   Catch::Contains("1.000 picture widths/s (13.33 px/frame at 320 px and 24 fps") &&
                   Catch::Contains("over the rule of thumb of 0.143 widths/s (1.90 px/frame") &&
                   Catch::Contains("motion blur") && Catch::Contains("a higher fps") &&
                   Catch::Contains("7.0 times the time"));
    // 6 degrees a second is 0.1 widths/s: under the limit, no warning.
    const CameraPath slow = turningPath("[0, 1, 0]", 6.0, 1.0, 60.0, 24.0, 3);
    CHECK(judderWarnings(slow, measureJudder(PathSampler(slow, OrientationMode::Slerp))).empty());
}

TEST_CASE("judder: the table's crossing column stays a column when the camera barely turns",
          "[judder]") {
    // 1e-4 degrees in a second at a fov of 60: a frame width in 6e5 s, shown as "> 100000".
    const CameraPath still = turningPath("[0, 1, 0]", 1e-4, 1.0, 60.0);
    std::ostringstream table;
    printJudderTable(table, still, measureJudder(PathSampler(still, OrientationMode::Slerp)));
    CHECK_THAT(table.str(), Catch::Contains("0 -> 1        0.000      0.00    > 100000\n"));
    // A camera that does not turn at all has no crossing time.
    const CameraPath fixed = turningPath("[0, 1, 0]", 0.0, 1.0, 60.0);
    std::ostringstream none;
    printJudderTable(none, fixed, measureJudder(PathSampler(fixed, OrientationMode::Slerp)));
    CHECK_THAT(none.str(), Catch::Contains("0 -> 1        0.000      0.00           -\n"));
}
