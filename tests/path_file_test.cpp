// Path files: loading, validation and the exact location of every message.
// YAML is built line by line (yamlLines) so each test's line numbers can be read
// off its own text; columns are counted from 1 as editors show them.

#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>

#include "path/path_file.h"
#include "path_test_support.h"

using namespace flypath;
using flypath::test::countOf;
using flypath::test::dump;
using flypath::test::parse;
using flypath::test::yamlLines;

namespace {

/// `keys:` and two keys at times 0 and 1, at [0, 0, 0] and [1, 0, 0], oriented
/// by the lines `first` and `second` (written with their indent, so that a
/// column reads off them): `keys:` is line 1, the keys start on lines 2 and 5,
/// their orientations are lines 4 and 7.
std::string twoKeysOrientedBy(const char* first, const char* second) {
    return yamlLines({"keys:", "  - time: 0", "    position: [0, 0, 0]", first, "  - time: 1",
                      "    position: [1, 0, 0]", second});
}

/// Two valid keys (twoKeysOrientedBy, identity quaternions), appended to
/// files that test something else.
std::string withTwoKeys(std::initializer_list<const char*> head) {
    const char* identity = "    quaternion: [1, 0, 0, 0]";
    return yamlLines(head) + twoKeysOrientedBy(identity, identity);
}

}  // namespace

TEST_CASE("the issue's example loads with every orientation form", "[yaml]") {
    const PathLoadResult r = parse(yamlLines({
        "fps: 24",                                          // 1
        "size: [320, 240]",                                 // 2
        "interpolation:",                                   // 3
        "  orientation: squad",                             // 4
        "  position: catmull-rom",                          // 5
        "  speed: keyed",                                   // 6
        "  euler_order: YXZ",                               // 7
        "keys:",                                            // 8
        "  - time: 0.0",                                    // 9
        "    position: [0, 1.6, -8]",                       // 10
        "    look_at: [0, 1, 0]",                           // 11
        "    up: [0, 1, 0]",                                // 12
        "    fov: 60",                                      // 13
        "  - time: 2.5",                                    // 14
        "    position: [4, 2, -4]",                         // 15
        "    quaternion: [0.92, 0, 0.38, 0]",               // 16
        "  - time: 5",                                      // 17
        "    position: [6, 2, 0]",                          // 18
        "    euler: {order: YXZ, degrees: [90, -10, 0]}",   // 19
        "  - time: 7",                                      // 20
        "    position: [6, 3, 4]",                          // 21
        "    axis_angle: {axis: [0, 1, 0], degrees: 120}",  // 22
    }));
    INFO(dump(r.diagnostics));
    REQUIRE(r.diagnostics.empty());
    const CameraPath& p = r.path;
    CHECK(p.fps == 24.0);
    CHECK(p.width == 320);
    CHECK(p.height == 240);
    CHECK(p.scene.empty());
    CHECK(p.orientation == OrientationMode::Squad);
    CHECK(p.position == PositionMode::CatmullRom);
    CHECK(p.speed == SpeedMode::Keyed);
    CHECK(p.eulerOrder.name() == "YXZ");
    REQUIRE(p.keys.size() == 4);
    CHECK(p.keys[0].where.line == 9);
    CHECK(p.keys[0].where.column == 5);
    CHECK(p.keys[3].where.line == 20);

    // look_at: the camera's +z points at the target, +y stays up.
    CHECK(p.keys[0].form == OrientationForm::LookAt);
    const Vec3 forward = rotate(p.keys[0].orientation, Vec3(0, 0, 1));
    const Vec3 expected = glm::normalize(Vec3(0, 1, 0) - Vec3(0, 1.6, -8));
    CHECK(glm::length(forward - expected) < 1e-12);
    CHECK(rotate(p.keys[0].orientation, Vec3(1, 0, 0)).y == Approx(0.0).margin(1e-12));

    // quaternion: normalized on load, sign as written.
    CHECK(p.keys[1].form == OrientationForm::Quaternion);
    CHECK(norm(p.keys[1].orientation) == Approx(1.0).epsilon(1e-14));
    CHECK(p.keys[1].orientation.w / p.keys[1].orientation.y == Approx(0.92 / 0.38));

    CHECK(p.keys[2].form == OrientationForm::Euler);
    REQUIRE(p.keys[2].eulerOrder);
    CHECK(p.keys[2].eulerDegrees == EulerAngles(90, -10, 0));
    CHECK(angleBetween(p.keys[2].orientation,
                       quatFromEuler(*parseEulerSequence("YXZ"), EulerAngles(90, -10, 0))) < 1e-12);

    CHECK(p.keys[3].form == OrientationForm::AxisAngle);
    CHECK(degrees(angleBetween(p.keys[3].orientation, identityQuat())) == Approx(120.0));
    CHECK(p.keys[3].fov == 60.0);
}

TEST_CASE("defaults: fps 24, 320x240, squad, catmull-rom, keyed, YXZ, fov 60", "[yaml]") {
    const PathLoadResult r = parse(withTwoKeys({}));
    INFO(dump(r.diagnostics));
    REQUIRE(r.diagnostics.empty());
    CHECK(r.path.fps == 24.0);
    CHECK(r.path.width == 320);
    CHECK(r.path.height == 240);
    CHECK(r.path.orientation == OrientationMode::Squad);
    CHECK(r.path.position == PositionMode::CatmullRom);
    CHECK(r.path.speed == SpeedMode::Keyed);
    CHECK(r.path.eulerOrder.name() == "YXZ");
    CHECK(r.path.keys[1].fov == 60.0);
}

TEST_CASE("euler_order defaults to the first Euler key's order", "[yaml]") {
    const PathLoadResult r = parse(yamlLines({
        "keys:",
        "  - time: 0",
        "    position: [0, 0, 0]",
        "    quaternion: [1, 0, 0, 0]",
        "  - time: 1",
        "    position: [1, 0, 0]",
        "    euler: {order: zxy, degrees: [10, 20, 30]}",
        "  - time: 2",
        "    position: [2, 0, 0]",
        "    euler: {order: XYZ, degrees: [10, 20, 30]}",
    }));
    INFO(dump(r.diagnostics));
    REQUIRE(!hasErrors(r.diagnostics));
    CHECK(r.path.eulerOrder.name() == "zxy");
}

TEST_CASE("frame: N keys are converted at the file's fps", "[yaml]") {
    const PathLoadResult r = parse(yamlLines({
        "fps: 10",
        "keys:",
        "  - frame: 0",
        "    position: [0, 0, 0]",
        "    quaternion: [1, 0, 0, 0]",
        "  - frame: 5",
        "    position: [1, 0, 0]",
        "    quaternion: [1, 0, 0, 0]",
    }));
    INFO(dump(r.diagnostics));
    REQUIRE(r.diagnostics.empty());
    CHECK(r.path.keys[0].time == 0.0);
    CHECK(r.path.keys[1].time == 0.5);
}

TEST_CASE("a YAML syntax error is reported at yaml-cpp's mark, 1-based", "[yaml]") {
    // Line 2 opens a flow list that is never closed; yaml-cpp stops on line 3.
    const PathLoadResult r = parse(yamlLines({
        "fps: 24",
        "size: [320, 240",
        "keys: []",
    }));
    REQUIRE(countOf(r.diagnostics, Severity::Error) == 1);
    const Diagnostic& d = r.diagnostics.front();
    CHECK(d.where.file == "test.yaml");
    CHECK(d.where.line == 3);
    CHECK(d.where.column == 5);
    CHECK(d.message.find("YAML syntax error") != std::string::npos);
    CHECK(formatDiagnostic(d).rfind("test.yaml:3:5: error: YAML syntax error", 0) == 0);
}

TEST_CASE("a bad indentation is a syntax error with its location", "[yaml]") {
    const PathLoadResult r = parse(yamlLines({
        "fps: 24",
        "  size: [320, 240]",
    }));
    REQUIRE(r.diagnostics.size() == 1);
    CHECK(r.diagnostics[0].where.line == 2);
    CHECK(r.diagnostics[0].message.find("YAML syntax error") != std::string::npos);
}

TEST_CASE("unknown fields get a did-you-mean at their own location", "[yaml]") {
    const PathLoadResult r = parse(yamlLines({
        "fsp: 24",                       // 1
        "interpolation:",                // 2
        "  orientaton: squad",           // 3
        "keys:",                         // 4
        "  - time: 0",                   // 5
        "    postion: [0, 0, 0]",        // 6
        "    quaternion: [1, 0, 0, 0]",  // 7
        "  - time: 1",                   // 8
        "    position: [1, 0, 0]",       // 9
        "    quaternion: [1, 0, 0, 0]",  // 10
        "    fob: 40",                   // 11
        "    whatever: 1",               // 12
    }));
    REQUIRE_ERROR_AT(r, 1, 1, "unknown field 'fsp' at the top level; did you mean 'fps'?");
    REQUIRE_ERROR_AT(r, 3, 3,
                     "unknown field 'orientaton' in 'interpolation'; did you mean 'orientation'?");
    REQUIRE_ERROR_AT(r, 6, 5, "unknown field 'postion' in key 0; did you mean 'position'?");
    REQUIRE_ERROR_AT(r, 5, 5, "key 0 has no 'position'");
    REQUIRE_ERROR_AT(r, 11, 5, "did you mean 'fov'?");
    // Nothing close: no suggestion, but the allowed fields are listed.
    REQUIRE_ERROR_AT(r, 12, 5, "unknown field 'whatever' in key 1 (allowed: time, frame,");
    INFO(dump(r.diagnostics));
    CHECK(countOf(r.diagnostics, Severity::Error) == 6);
    // Collected in file order.
    for (std::size_t i = 1; i < r.diagnostics.size(); ++i) {
        CHECK(r.diagnostics[i - 1].where.line <= r.diagnostics[i].where.line);
    }
}

TEST_CASE("a duplicate field is an error naming the first one's line", "[yaml]") {
    const PathLoadResult r = parse(withTwoKeys({"fps: 24", "fps: 30"}));
    REQUIRE_ERROR_AT(r, 2, 1, "duplicate field 'fps' at the top level (first given at line 1)");
}

TEST_CASE("enum values list the allowed ones", "[yaml]") {
    const PathLoadResult r = parse(withTwoKeys({
        "interpolation:",        // 1
        "  orientation: sqaud",  // 2
        "  position: bezier",    // 3
        "  speed: fast",         // 4
        "  euler_order: Yxz",    // 5
    }));
    REQUIRE_ERROR_AT(
        r, 2, 16,
        "unknown orientation mode 'sqaud'; did you mean 'squad'? "
        "Allowed: squad, squad-timed, spline, tcb, slerp, nlerp, euler, look-at, follow");
    REQUIRE_ERROR_AT(r, 3, 13, "unknown position mode 'bezier'");
    REQUIRE_ERROR_AT(r, 3, 13, "Allowed: catmull-rom, centripetal, linear");
    REQUIRE_ERROR_AT(r, 4, 10, "unknown speed mode 'fast'");
    REQUIRE_ERROR_AT(r, 4, 10, "Allowed: keyed, constant");
    REQUIRE_ERROR_AT(r, 5, 16, "did you mean 'YXZ' (intrinsic, rotating axes) or 'yxz' (extrinsic");
}

TEST_CASE("an Euler order that is none of the 24 lists them", "[yaml]") {
    const PathLoadResult r = parse(twoKeysOrientedBy("    euler: {order: XYY, degrees: [0, 0, 0]}",
                                                     "    euler: {order: YXZ, degrees: [0, 0]}"));
    // "    euler: {order: " is 19 characters.
    REQUIRE_ERROR_AT(r, 4, 20, "unknown Euler order 'XYY'");
    REQUIRE_ERROR_AT(r, 4, 20, "XYZ, XZY, YXZ, YZX, ZXY, ZYX, XYX, XZX, YXY, YZY, ZXZ, ZYZ, xyz");
    REQUIRE_ERROR_AT(r, 7, 34,
                     "'degrees' must be [a, b, c] in the order's axis order, got 2 values");
}

TEST_CASE("wrong types say what was expected and what was found", "[yaml]") {
    SECTION("numbers") {
        const PathLoadResult r = parse(withTwoKeys({"fps: [24]", "size: '320x240'"}));
        REQUIRE_ERROR_AT(r, 1, 6, "'fps' must be a number, got a list");
        REQUIRE_ERROR_AT(
            r, 2, 7, "'size' must be [width, height] in pixels, got the quoted text \"320x240\"");
    }
    SECTION("quoted numbers are text") {
        const PathLoadResult r = parse(withTwoKeys({"fps: '24'"}));
        REQUIRE_ERROR_AT(r, 1, 6, "'fps' must be a number, got the quoted text \"24\"");
    }
    SECTION("vectors") {
        const PathLoadResult r = parse(yamlLines({
            "keys:",
            "  - time: 0",
            "    position: abc",
            "    quaternion: [1, 0, 0, 0]",
            "  - time: one",
            "    position: [1, 2]",
            "    quaternion: {w: 1}",
        }));
        REQUIRE_ERROR_AT(r, 3, 15, "'position' must be [x, y, z], got 'abc'");
        REQUIRE_ERROR_AT(r, 5, 11, "'time' must be a number, got 'one'");
        REQUIRE_ERROR_AT(r, 6, 15, "'position' must be [x, y, z], got 2 values");
        REQUIRE_ERROR_AT(r, 7, 17, "'quaternion' must be [w, x, y, z], got a map");
    }
    SECTION("keys must be a list of maps") {
        const PathLoadResult r = parse(yamlLines({"keys: 5"}));
        REQUIRE_ERROR_AT(r, 1, 7, "'keys' must be a list of keys");
        const PathLoadResult r2 = parse(yamlLines({"keys:", "  - 5", "  - [1]"}));
        REQUIRE_ERROR_AT(r2, 2, 5, "key 0 must be a map of fields");
        REQUIRE_ERROR_AT(r2, 3, 5, "key 1 must be a map of fields");
    }
    SECTION("a value left empty") {
        const PathLoadResult r = parse(withTwoKeys({"fps:"}));
        REQUIRE_ERROR_AT(r, 1, 1, "'fps' has no value; expected a number");
    }
}

TEST_CASE("non-finite numbers are errors wherever they are", "[yaml]") {
    const PathLoadResult r = parse(yamlLines({
        "fps: .inf",                                        // 1
        "keys:",                                            // 2
        "  - time: 1e999",                                  // 3
        "    position: [0, .inf, 0]",                       // 4
        "    quaternion: [1, 0, -.inf, 0]",                 // 5
        "    fov: .nan",                                    // 6
        "  - time: 1",                                      // 7
        "    position: [1, 0, 0]",                          // 8
        "    axis_angle: {axis: [0, 1, 0], degrees: nan}",  // 9
    }));
    REQUIRE_ERROR_AT(r, 1, 6, "'fps' must be a finite number, got .inf");
    REQUIRE_ERROR_AT(r, 3, 11, "'time' must be a finite number, got 1e999 (out of range)");
    REQUIRE_ERROR_AT(r, 4, 19, "y of 'position' must be a finite number, got .inf");
    REQUIRE_ERROR_AT(r, 5, 24, "y of 'quaternion' must be a finite number, got -.inf");
    REQUIRE_ERROR_AT(r, 6, 10, "'fov' must be a finite number, got .nan");
    // "    axis_angle: {axis: [0, 1, 0], degrees: " is 43 characters.
    REQUIRE_ERROR_AT(r, 9, 44, "'degrees' must be a finite number, got nan");
}

TEST_CASE("key times must strictly increase, every offender is reported", "[yaml]") {
    const PathLoadResult r = parse(yamlLines({
        "keys:",                         // 1
        "  - time: 1",                   // 2
        "    position: [0, 0, 0]",       // 3
        "    quaternion: [1, 0, 0, 0]",  // 4
        "  - time: 1",                   // 5
        "    position: [1, 0, 0]",       // 6
        "    quaternion: [1, 0, 0, 0]",  // 7
        "  - time: 0.5",                 // 8
        "    position: [2, 0, 0]",       // 9
        "    quaternion: [1, 0, 0, 0]",  // 10
    }));
    REQUIRE_ERROR_AT(
        r, 5, 11,
        "key 1: time 1 is not after key 0's time 1 (line 2); key times must strictly increase");
    REQUIRE_ERROR_AT(r, 8, 11, "key 2: time 0.5 is not after key 1's time 1 (line 5)");
    CHECK(countOf(r.diagnostics, Severity::Error) == 2);
}

TEST_CASE("time: or frame: N, exactly one, frame a whole number", "[yaml]") {
    const PathLoadResult r = parse(yamlLines({
        "fps: 10",                       // 1
        "keys:",                         // 2
        "  - time: 0",                   // 3
        "    frame: 0",                  // 4
        "    position: [0, 0, 0]",       // 5
        "    quaternion: [1, 0, 0, 0]",  // 6
        "  - frame: 2.5",                // 7
        "    position: [1, 0, 0]",       // 8
        "    quaternion: [1, 0, 0, 0]",  // 9
        "  - position: [2, 0, 0]",       // 10
        "    quaternion: [1, 0, 0, 0]",  // 11
        "  - frame: -3",                 // 12
        "    position: [3, 0, 0]",       // 13
        "    quaternion: [1, 0, 0, 0]",  // 14
        "  - frame: 40",                 // 15
        "    position: [4, 0, 0]",       // 16
        "    quaternion: [1, 0, 0, 0]",  // 17
        "  - time: 3.5",                 // 18
        "    position: [5, 0, 0]",       // 19
        "    quaternion: [1, 0, 0, 0]",  // 20
    }));
    REQUIRE_ERROR_AT(r, 4, 5, "key 0 has both 'time' and 'frame'; give one");
    REQUIRE_ERROR_AT(
        r, 7, 12,
        "'frame' must be a whole frame number (0 or more), got 2.5; use 'time' for seconds");
    REQUIRE_ERROR_AT(r, 10, 5, "key 2 has no 'time' (seconds) or 'frame'");
    REQUIRE_ERROR_AT(r, 12, 12, "'frame' must be a whole frame number (0 or more), got -3");
    // frame 40 at 10 fps is 4 s: the key after it, at 3.5 s, goes back in time.
    REQUIRE_ERROR_AT(r, 18, 11, "key 5: time 3.5 is not after key 4's frame 40 (4 s) (line 15)");
    CHECK(countOf(r.diagnostics, Severity::Error) == 5);
}

TEST_CASE("a path needs at least 2 keys", "[yaml]") {
    const PathLoadResult one = parse(yamlLines({
        "fps: 24",
        "keys:",
        "  - time: 0",
        "    position: [0, 0, 0]",
        "    quaternion: [1, 0, 0, 0]",
    }));
    REQUIRE_ERROR_AT(one, 2, 1, "a path needs at least 2 keys, found 1");
    const PathLoadResult none = parse(yamlLines({"keys: []"}));
    REQUIRE_ERROR_AT(none, 1, 1, "a path needs at least 2 keys, found 0");
    const PathLoadResult missing = parse(yamlLines({"fps: 24"}));
    REQUIRE_ERROR_AT(missing, 1, 1, "the path has no 'keys'");
}

TEST_CASE("each key has exactly one orientation form", "[yaml]") {
    const PathLoadResult r = parse(yamlLines({
        "keys:",                                        // 1
        "  - time: 0",                                  // 2
        "    position: [0, 0, 0]",                      // 3
        "  - time: 1",                                  // 4
        "    position: [1, 0, 0]",                      // 5
        "    quaternion: [1, 0, 0, 0]",                 // 6
        "    euler: {order: YXZ, degrees: [0, 0, 0]}",  // 7
    }));
    REQUIRE_ERROR_AT(
        r, 2, 5,
        "key 0 has no orientation; give exactly one of look_at, quaternion, euler, axis_angle");
    REQUIRE_ERROR_AT(
        r, 7, 5, "key 1 has two orientations, 'quaternion' (line 6) and 'euler'; keep exactly one");
    CHECK(countOf(r.diagnostics, Severity::Error) == 2);
}

TEST_CASE("a zero or non-finite quaternion is an error", "[yaml]") {
    const PathLoadResult r =
        parse(twoKeysOrientedBy("    quaternion: [0, 0, 0, 0]", "    quaternion: [1, nan, 0, 0]"));
    REQUIRE_ERROR_AT(r, 4, 17, "'quaternion' has zero length");
    REQUIRE_ERROR_AT(r, 7, 21, "x of 'quaternion' must be a finite number, got nan");
}

TEST_CASE("axis_angle needs a non-zero axis", "[yaml]") {
    const PathLoadResult r = parse(twoKeysOrientedBy(
        "    axis_angle: {axis: [0, 0, 0], degrees: 10}", "    axis_angle: {degrees: 10}"));
    // "    axis_angle: {axis: " is 23 characters.
    REQUIRE_ERROR_AT(r, 4, 24, "'axis' has zero length");
    REQUIRE_ERROR_AT(r, 7, 5, "'axis_angle' has no 'axis'");
}

TEST_CASE("look_at must not sit on the camera, up must not be along the view", "[yaml]") {
    const PathLoadResult r = parse(yamlLines({
        "keys:",                    // 1
        "  - time: 0",              // 2
        "    position: [1, 2, 3]",  // 3
        "    look_at: [1, 2, 3]",   // 4
        "  - time: 1",              // 5
        "    position: [0, 0, 0]",  // 6
        "    look_at: [0, 5, 0]",   // 7
        "    up: [0, 2, 0]",        // 8
        "  - time: 2",              // 9
        "    position: [0, 0, 0]",  // 10
        "    look_at: [0, -3, 0]",  // 11
        "  - time: 3",              // 12
        "    position: [0, 0, 0]",  // 13
        "    look_at: [0, 0, 1]",   // 14
        "    up: [0, 0, 0]",        // 15
    }));
    REQUIRE_ERROR_AT(r, 4, 14,
                     "'look_at' [1, 2, 3] is the camera position; the view direction is undefined");
    REQUIRE_ERROR_AT(r, 8, 9, "'up' [0, 2, 0] is parallel to the view direction [0, 5, 0]");
    REQUIRE_ERROR_AT(r, 11, 14, "key 2 looks straight along the default up +y");
    REQUIRE_ERROR_AT(r, 15, 9, "'up' has zero length");
    CHECK(countOf(r.diagnostics, Severity::Error) == 4);
}

TEST_CASE("up is only for look_at keys", "[yaml]") {
    const PathLoadResult r = parse(yamlLines({
        "keys:",
        "  - time: 0",
        "    position: [0, 0, 0]",
        "    quaternion: [1, 0, 0, 0]",
        "    up: [0, 1, 0]",
        "  - time: 1",
        "    position: [1, 0, 0]",
        "    quaternion: [1, 0, 0, 0]",
    }));
    REQUIRE_ERROR_AT(r, 5, 5, "'up' is only used with 'look_at'");
}

TEST_CASE("fps and size must be positive, fov inside (0, 180)", "[yaml]") {
    SECTION("fps") {
        REQUIRE_ERROR_AT(parse(withTwoKeys({"fps: 0"})), 1, 6, "'fps' must be positive, got 0");
        REQUIRE_ERROR_AT(parse(withTwoKeys({"fps: -24"})), 1, 6, "'fps' must be positive, got -24");
    }
    SECTION("size") {
        const PathLoadResult r = parse(withTwoKeys({"size: [0, 240.5]"}));
        REQUIRE_ERROR_AT(r, 1, 8,
                         "the width in 'size' must be a positive whole number of pixels, got 0");
        REQUIRE_ERROR_AT(
            r, 1, 11, "the height in 'size' must be a positive whole number of pixels, got 240.5");
        REQUIRE_ERROR_AT(parse(withTwoKeys({"size: [320]"})), 1, 7,
                         "'size' must be [width, height] in pixels, got 1 value");
    }
    SECTION("fov") {
        const PathLoadResult r = parse(yamlLines({
            "keys:",
            "  - time: 0",
            "    position: [0, 0, 0]",
            "    quaternion: [1, 0, 0, 0]",
            "    fov: 0",
            "  - time: 1",
            "    position: [1, 0, 0]",
            "    quaternion: [1, 0, 0, 0]",
            "    fov: 180",
            "  - time: 2",
            "    position: [1, 0, 0]",
            "    quaternion: [1, 0, 0, 0]",
            "    fov: 179.5",
        }));
        REQUIRE_ERROR_AT(r, 5, 10,
                         "'fov' must be between 0 and 180 degrees (both excluded), got 0");
        REQUIRE_ERROR_AT(r, 9, 10,
                         "'fov' must be between 0 and 180 degrees (both excluded), got 180");
        CHECK(countOf(r.diagnostics, Severity::Error) == 2);
    }
}

TEST_CASE("scene: resolved against the path file's folder, and must exist", "[yaml]") {
    const std::filesystem::path root =
        std::filesystem::path(FLYPATH_TEST_OUTPUT_DIR) / "path_file_test";
    std::filesystem::create_directories(root / "scenes");
    std::filesystem::create_directories(root / "paths");
    std::ofstream(root / "scenes" / "box.pov") << "// test scene\n";
    const std::filesystem::path pathFile = root / "paths" / "p.yaml";

    SECTION("an existing scene is stored absolute and normalized") {
        const PathLoadResult r = parsePathText(withTwoKeys({"scene: ../scenes/box.pov"}), pathFile);
        INFO(dump(r.diagnostics));
        REQUIRE(r.diagnostics.empty());
        CHECK(r.path.scene.is_absolute());
        CHECK(r.path.scene == (root / "scenes" / "box.pov").lexically_normal());
        CHECK(r.path.file == pathFile);
    }
    SECTION("a missing one is a warning naming where it was looked for: only rendering needs it") {
        const PathLoadResult r =
            parsePathText(withTwoKeys({"scene: ../scenes/nowhere.pov"}), pathFile);
        CHECK_FALSE(hasErrors(r.diagnostics));
        REQUIRE_WARNING_AT(r, 1, 8,
                           "scene file '../scenes/nowhere.pov' does not exist (looked for " +
                               (root / "scenes" / "nowhere.pov").lexically_normal().string());
        CHECK(r.diagnostics.front().where.file == pathFile.string());
    }
    SECTION("a directory is not a scene") {
        const PathLoadResult r = parsePathText(withTwoKeys({"scene: ../scenes"}), pathFile);
        REQUIRE_ERROR_AT(r, 1, 8, "is a directory");
    }
}

TEST_CASE("all problems of a file come in one run, in file order", "[yaml]") {
    const PathLoadResult r = parse(yamlLines({
        "fps: 0",                               // 1
        "size: [320, -1]",                      // 2
        "interpolation: {orientation: squid}",  // 3
        "keys:",                                // 4
        "  - time: 0",                          // 5
        "    position: [0, 0]",                 // 6
        "    quaternion: [0, 0, 0, 0]",         // 7
        "  - time: 0",                          // 8
        "    position: [1, 0, 0]",              // 9
        "    look_at: [1, 0, 0]",               // 10
        "    fov: 200",                         // 11
    }));
    INFO(dump(r.diagnostics));
    REQUIRE(countOf(r.diagnostics, Severity::Error) == 8);
    CHECK(hasErrors(r.diagnostics));
    const std::vector<std::pair<int, int>> expected = {{1, 6},  {2, 13}, {3, 30},  {6, 15},
                                                       {7, 17}, {8, 11}, {10, 14}, {11, 10}};
    for (std::size_t i = 0; i < expected.size(); ++i) {
        CHECK(r.diagnostics[i].where.line == expected[i].first);
        CHECK(r.diagnostics[i].where.column == expected[i].second);
    }
}

TEST_CASE("empty files, non-map files and extra documents", "[yaml]") {
    REQUIRE_ERROR_AT(parse(""), 1, 1, "the path file is empty");
    REQUIRE_ERROR_AT(parse(yamlLines({"- a", "- b"})), 1, 1, "a path file must be a map of fields");
    const PathLoadResult r = parse(withTwoKeys({"fps: 24"}) + "---\nfps: 30\n");
    REQUIRE_ERROR_AT(r, 10, 1, "a path file holds one YAML document");
}

TEST_CASE("loadPathFile reports an unreadable file without a position", "[yaml]") {
    const PathLoadResult r = loadPathFile("/nonexistent/flypath/path.yaml");
    REQUIRE(r.diagnostics.size() == 1);
    CHECK(r.diagnostics[0].severity == Severity::Error);
    CHECK(r.diagnostics[0].where.line == 0);
    CHECK(formatDiagnostic(r.diagnostics[0]) ==
          "/nonexistent/flypath/path.yaml: error: the path file does not exist");
    CHECK_THROWS_AS(loadPathFileOrThrow("/nonexistent/flypath/path.yaml"), InputError);
}

TEST_CASE("look-at mode needs look_at in every key", "[yaml]") {
    const PathLoadResult r = parse(yamlLines({
        "interpolation:",                // 1
        "  orientation: look-at",        // 2
        "keys:",                         // 3
        "  - time: 0",                   // 4
        "    position: [0, 0, 0]",       // 5
        "    look_at: [0, 0, 1]",        // 6
        "  - time: 1",                   // 7
        "    position: [1, 0, 0]",       // 8
        "    quaternion: [1, 0, 0, 0]",  // 9
    }));
    REQUIRE_ERROR_AT(r, 7, 5,
                     "orientation: look-at needs a 'look_at' in every key; key 1 (line 7) is "
                     "oriented by 'quaternion' instead");
    // The same check runs for a mode chosen on the command line.
    const PathLoadResult squad = parse(twoKeysOrientedBy(
        "    look_at: [0, 0, 1]", "    axis_angle: {axis: [0, 1, 0], degrees: 10}"));
    REQUIRE(squad.diagnostics.empty());
    const std::vector<Diagnostic> lookAt = checkPathForMode(squad.path, OrientationMode::LookAt);
    REQUIRE(lookAt.size() == 1);
    CHECK(lookAt[0].where.line == 5);
    CHECK(lookAt[0].message.find("key 1 (line 5) is oriented by 'axis_angle' instead") !=
          std::string::npos);
}

TEST_CASE("look-at: a target the camera flies through is an error between keys", "[yaml]") {
    const PathLoadResult r = parse(yamlLines({
        "interpolation: {orientation: look-at, position: linear}",  // 1
        "keys:",                                                    // 2
        "  - time: 0",                                              // 3
        "    position: [0, 0, -1]",                                 // 4
        "    look_at: [0, 0, 0]",                                   // 5
        "  - time: 1",                                              // 6
        "    position: [0, 0, 1]",                                  // 7
        "    look_at: [0, 0, 0]",                                   // 8
        "    up: [0, 1, 0]",                                        // 9
    }));
    REQUIRE_ERROR_AT(r, 3, 5,
                     "between key 0 (line 3) and key 1 (line 6) the camera reaches its "
                     "interpolated look_at target (near t = 0.500 s)");
}

TEST_CASE("warning: a turn written as 180 degrees or more", "[yaml]") {
    SECTION("Euler keys 0 -> 270 degrees of yaw: squad turns 90 to the left") {
        const PathLoadResult r =
            parse(twoKeysOrientedBy("    euler: {order: YXZ, degrees: [0, 0, 0]}",
                                    "    euler: {order: YXZ, degrees: [270, 0, 0]}"));
        REQUIRE(!hasErrors(r.diagnostics));
        REQUIRE(r.diagnostics.size() == 1);
        REQUIRE_WARNING_AT(r, 5, 5,
                           "key 1 (line 5) is written 270.0 degrees round from key 0 (line 2); "
                           "squad takes the shorter way: 90.0 degrees about the world axis "
                           "[0.000, -1.000, 0.000] (a turn to the left). Add a key in between "
                           "if you meant the long way");
    }
    SECTION("an exact half turn: both ways are equally short") {
        const PathLoadResult r = parse(yamlLines({
            "interpolation: {orientation: slerp}",
            "keys:",
            "  - time: 0",
            "    position: [0, 0, 0]",
            "    quaternion: [1, 0, 0, 0]",
            "  - time: 1",
            "    position: [1, 0, 0]",
            "    quaternion: [0, 0, 1, 0]",
        }));
        REQUIRE(r.diagnostics.size() == 1);
        REQUIRE_WARNING_AT(r, 6, 5,
                           "key 1 (line 6) is a half turn (180 degrees) from key 0 (line 3): both "
                           "ways round are equally short; slerp turns about the world axis "
                           "[0.000, 1.000, 0.000] (a turn to the right). Add a key in between to "
                           "choose the way");
    }
    SECTION("a quaternion written in the far hemisphere") {
        // 20 degrees of pitch written with a negated second key: 340 degrees as written.
        const PathLoadResult r = parse(
            twoKeysOrientedBy("    quaternion: [1, 0, 0, 0]",
                              "    quaternion: [-0.984807753012208, 0.17364817766693, 0, 0]"));
        REQUIRE_WARNING_AT(r, 5, 5, "is written 340.0 degrees round");
        REQUIRE_WARNING_AT(
            r, 5, 5, "20.0 degrees about the world axis [-1.000, 0.000, 0.000] (pitching up)");
    }
    SECTION("keys of different forms: only the rotation between them counts") {
        // yaw -175 as an axis-angle, then yaw 115 as Euler: 290 degrees apart as
        // numbers, but each form's sign is its own; the turn is 70 degrees.
        const PathLoadResult r =
            parse(twoKeysOrientedBy("    axis_angle: {axis: [0, -1, 0], degrees: 175}",
                                    "    euler: {order: YXZ, degrees: [115, 0, 0]}"));
        INFO(dump(r.diagnostics));
        CHECK(r.diagnostics.empty());
    }
    SECTION("axis-angle keys 0 -> 270 degrees about one axis") {
        const PathLoadResult r =
            parse(twoKeysOrientedBy("    axis_angle: {axis: [1, 0, 0], degrees: 0}",
                                    "    axis_angle: {axis: [1, 0, 0], degrees: 270}"));
        REQUIRE_WARNING_AT(r, 5, 5, "is written 270.0 degrees round");
        REQUIRE_WARNING_AT(
            r, 5, 5, "90.0 degrees about the world axis [-1.000, 0.000, 0.000] (pitching up)");
    }
    SECTION("turns under 180 degrees and look_at keys give no warning") {
        const PathLoadResult r = parse(yamlLines({
            "keys:",
            "  - time: 0",
            "    position: [0, 0, 0]",
            "    euler: {order: YXZ, degrees: [0, 0, 0]}",
            "  - time: 1",
            "    position: [1, 0, 0]",
            "    euler: {order: YXZ, degrees: [179, 0, 0]}",
            "  - time: 2",
            "    position: [2, 0, 0]",
            "    look_at: [2, 0, -5]",
        }));
        INFO(dump(r.diagnostics));
        CHECK(r.diagnostics.empty());
    }
}

TEST_CASE("warning: orientation: euler sweeps as written", "[yaml]") {
    const PathLoadResult r = parse(yamlLines({
        "interpolation:",                                 // 1
        "  orientation: euler",                           // 2
        "keys:",                                          // 3
        "  - time: 0",                                    // 4
        "    position: [0, 0, 0]",                        // 5
        "    euler: {order: YXZ, degrees: [350, 0, 0]}",  // 6
        "  - time: 1",                                    // 7
        "    position: [1, 0, 0]",                        // 8
        "    euler: {order: YXZ, degrees: [10, 0, 0]}",   // 9
    }));
    REQUIRE(r.diagnostics.size() == 1);
    REQUIRE_WARNING_AT(r, 7, 5,
                       "orientation: euler sweeps the YXZ angles from key 0 (line 4) as written: "
                       "the first angle (about Y) by 340.0 degrees (350.0 -> 10.0); the "
                       "quaternion modes turn 20.0 degrees the short way. Add a key in "
                       "between to remove the doubt");
}

TEST_CASE("warning: Euler keys within 5 degrees of gimbal lock under orientation: euler",
          "[yaml]") {
    const auto text = [](const char* mode) {
        return yamlLines({
            "interpolation:",                                   // 1
            mode,                                               // 2
            "keys:",                                            // 3
            "  - time: 0",                                      // 4
            "    position: [0, 0, 0]",                          // 5
            "    euler: {order: YXZ, degrees: [0, 0, 0]}",      // 6
            "  - time: 1",                                      // 7
            "    position: [1, 0, 0]",                          // 8
            "    euler: {order: YXZ, degrees: [0, 87, 0]}",     // 9
            "  - time: 2",                                      // 10
            "    position: [2, 0, 0]",                          // 11
            "    axis_angle: {axis: [1, 0, 0], degrees: -89}",  // 12
            "  - time: 3",                                      // 13
            "    position: [3, 0, 0]",                          // 14
            "    euler: {order: YXZ, degrees: [0, 80, 0]}",     // 15
        });
    };
    const PathLoadResult r = parse(text("  orientation: euler"));
    INFO(dump(r.diagnostics));
    REQUIRE(r.diagnostics.size() == 2);
    REQUIRE_WARNING_AT(
        r, 7, 5, "key 1 (line 7) is 3.00 degrees from gimbal lock in YXZ (middle angle 87.00)");
    // A key written otherwise is converted to YXZ first, then checked.
    REQUIRE_WARNING_AT(
        r, 10, 5, "key 2 (line 10) is 1.00 degrees from gimbal lock in YXZ (middle angle -89.00)");
    // Not a concern of the quaternion modes.
    CHECK(parse(text("  orientation: squad")).diagnostics.empty());
}

TEST_CASE("warning: speed: constant where the camera does not move", "[yaml]") {
    const PathLoadResult still = parse(yamlLines({
        "interpolation: {speed: constant}",
        "keys:",
        "  - time: 0",
        "    position: [0, 0, 0]",
        "    quaternion: [1, 0, 0, 0]",
        "  - time: 1",
        "    position: [0, 0, 0]",
        "    axis_angle: {axis: [0, 1, 0], degrees: 90}",
    }));
    REQUIRE_WARNING_AT(still, 3, 5, "speed: constant, but the camera never moves");
    const PathLoadResult hover = parse(yamlLines({
        "interpolation: {speed: constant, position: linear}",
        "keys:",
        "  - time: 0",
        "    position: [0, 0, 0]",
        "    quaternion: [1, 0, 0, 0]",
        "  - time: 1",
        "    position: [0, 0, 0]",
        "    axis_angle: {axis: [0, 1, 0], degrees: 90}",
        "  - time: 2",
        "    position: [5, 0, 0]",
        "    axis_angle: {axis: [0, 1, 0], degrees: 90}",
    }));
    REQUIRE(hover.diagnostics.size() == 1);
    REQUIRE_WARNING_AT(hover, 6, 5,
                       "the camera does not move between key 0 (line 3) and key 1 (line 6), so "
                       "what happens there (a 90.0 degree turn) takes no time");
}

TEST_CASE("every shipped path in paths/ loads without errors", "[yaml][paths]") {
    const std::filesystem::path dir = std::filesystem::path(FLYPATH_SOURCE_DIR) / "paths";
    std::vector<std::filesystem::path> files;
    if (std::filesystem::is_directory(dir)) {
        for (const auto& entry : std::filesystem::directory_iterator(dir)) {
            if (entry.path().extension() == ".yaml")
                files.push_back(entry.path());
        }
    }
    // The paths ship with the project: none found is a broken checkout or a
    // wrong FLYPATH_SOURCE_DIR, not a pass.
    INFO("looked in " << dir.string());
    REQUIRE_FALSE(files.empty());
    for (const std::filesystem::path& file : files) {
        const PathLoadResult r = loadPathFile(file);
        INFO(file.string() << "\n" << dump(r.diagnostics));
        CHECK(!hasErrors(r.diagnostics));
    }
}

TEST_CASE("a misspelt orientation field is reported as that, not first as a key without one",
          "[yaml]") {
    const PathLoadResult r = parse(yamlLines({
        "keys:",                                        // 1
        "  - time: 0",                                  // 2
        "    position: [0, 0, 0]",                      // 3
        "    lookat: [0, 0, 1]",                        // 4
        "  - time: 1",                                  // 5
        "    position: [0, 0, 1]",                      // 6
        "    euler: {order: ypr, degrees: [0, 0, 0]}",  // 7
        "  - time: 2",                                  // 8
        "    position: [0, 0, 2]",                      // 9
    }));
    REQUIRE_ERROR_AT(r, 4, 5, "unknown field 'lookat' in key 0; did you mean 'look_at'?");
    for (const Diagnostic& d : r.diagnostics)
        CHECK_THAT(d.message, !Catch::Contains("key 0 has no orientation"));
    // A key with no orientation field at all still says so.
    REQUIRE_ERROR_AT(r, 8, 5, "key 2 has no orientation; give exactly one of");
    // "'ypr' Allowed" had no stop between the sentences.
    REQUIRE_ERROR_AT(r, 7, 20, "unknown Euler order 'ypr'. Allowed: the 24 scipy names");
}
