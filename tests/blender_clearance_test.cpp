// `check --clearance` through Blender (render/blender/blender_clearance.h, the probe script
// blender/scripts/clearance_probe.py): the cases of tests/cli_clearance_test.sh through the
// Blender gallery (scenes/gallery_blend.py) and two small generated scenes
// (tests/blender/clearance_scenes.py): a keyed ball crossing a path, and objects with
// hostile names. The [clearance] cases here need no Blender: the probe file and the strict
// reading of the results.

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <sstream>
#include <string>

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include "blender/camera_frames.h"
#include "blender/clearance_probe.h"
#include "blender_test_support.h"
#include "commands/clearance_check.h"
#include "core/atomic_file.h"
#include "core/error.h"
#include "path/clearance_fan.h"
#include "path/path_file.h"

using namespace flypath;
namespace fs = std::filesystem;

namespace {

fs::path outputDir() {
    const fs::path dir = fs::path(FLYPATH_TEST_OUTPUT_DIR) / "blender_clearance";
    fs::create_directories(dir);
    return dir;
}

/// A path file `name` over `scene` with `keys` (YAML flow maps, one a line).
CameraPath pathOver(const std::string& name, const fs::path& scene, int fps,
                    const std::string& keys) {
    const fs::path file = outputDir() / name;
    writeFileAtomically(file, "fps: " + std::to_string(fps) +
                                  "\nsize: [32, 24]\nscene: " + scene.string() +
                                  "\ninterpolation: {position: linear, orientation: slerp}\n"
                                  "keys:\n" +
                                  keys);
    const PathLoadResult loaded = loadPathFile(file);
    REQUIRE(loaded.diagnostics.empty());
    return loaded.path;
}

/// tests/blender/clearance_scenes.py's scene KIND, built once (under a temporary name, then
/// renamed, as blendFromScript does).
fs::path clearanceScene(const std::string& kind) {
    const fs::path blend = outputDir() / (kind + ".blend");
    const fs::path script = test::blenderTestScript("clearance_scenes.py");
    if (fs::exists(blend) && fs::last_write_time(blend) > fs::last_write_time(script))
        return blend;
    const fs::path temporary = temporaryFileKeepingExtension(blend);
    const ExitStatus status =
        test::runBlender({"--python", script.string(), "--", kind, temporary.string()},
                         outputDir() / (kind + "_blend.log"));
    REQUIRE(status.ok());
    fs::rename(temporary, blend);
    return blend;
}

ClearanceCurve measure(const CameraPath& path, double limit, int steps) {
    ClearanceCheckOptions options;
    options.limit = limit;
    options.steps = steps;
    std::ostringstream err;
    return measureClearance(path, options, err);
}

std::string report(const CameraPath& path, const ClearanceCurve& curve, int& code) {
    ClearanceCheckOptions options;
    options.limit = curve.limit;
    options.steps = curve.steps;
    std::ostringstream out;
    code = reportClearance(path, curve, options, out);
    return out.str();
}

}  // namespace

TEST_CASE("the Blender probe casts the one fan, turned into Blender's frame", "[clearance]") {
    std::vector<ClearancePoint> points(2);
    points[0].index = 7;
    points[0].frame = 3.0;
    points[0].position = Vec3(1, 2, 3);
    points[1].index = 8;
    points[1].frame = 3.25;
    points[1].position = Vec3(-1, 0.5, 4);
    const nlohmann::json probes = nlohmann::json::parse(blender::clearanceProbeInput(points));
    const std::vector<Vec3> fan = probeDirections(kProbeDirections);
    REQUIRE(probes["directions"].size() == fan.size());
    for (std::size_t i = 0; i < fan.size(); ++i) {
        const Vec3 b = blender::toBlenderPoint(fan[i]);
        CHECK(probes["directions"][i] == nlohmann::json::array({b.x, b.y, b.z}));
    }
    CHECK(probes["refine"]["up"] == nlohmann::json::array({0.0, 0.0, 1.0}));
    CHECK(probes["refine"]["rounds"] == kRefineMaxRounds);
    CHECK(probes["points"][0]["frame"] == 3);
    CHECK(probes["points"][0]["subframe"] == 0.0);
    CHECK(probes["points"][1]["index"] == 8);
    CHECK(probes["points"][1]["frame"] == 3);
    CHECK(probes["points"][1]["subframe"] == 0.25);
    CHECK(probes["points"][1]["position"] == nlohmann::json::array({-1.0, 4.0, 0.5}));
}

TEST_CASE("Blender's clearance results are read strictly, names as bytes", "[clearance]") {
    const blender::BlenderProbeResults parsed = blender::parseClearanceResults(
        "{\"index\": 3, \"distance\": 0.25, \"inside\": false, \"object\": \"610a22ff\"}\n"
        "{\"index\": 4, \"distance\": null, \"inside\": true, \"object\": \"\"}\n");
    REQUIRE(parsed.results.size() == 2);
    CHECK(parsed.results[0].index == 3);
    CHECK(parsed.results[0].distance == 0.25);
    CHECK(parsed.results[0].object == std::string("a\n\"\xff"));
    CHECK(std::isinf(parsed.results[1].distance));
    CHECK(parsed.results[1].inside);
    CHECK(blender::parseClearanceResults("{\"error\": \"no scene\"}\n").error == "no scene");
    for (const char* bad :
         {"flypath_clearance 0 1 0\n", "{\"index\": 1, \"distance\": 1, \"inside\": false}\n",
          "{\"index\": -1, \"distance\": 1, \"inside\": false, \"object\": \"\"}\n",
          "{\"index\": 1, \"distance\": -1, \"inside\": false, \"object\": \"\"}\n",
          "{\"index\": 1, \"distance\": 1, \"inside\": 0, \"object\": \"\"}\n",
          "{\"index\": 1, \"distance\": 1, \"inside\": false, \"object\": \"6\"}\n",
          "{\"index\": 1, \"distance\": 1, \"inside\": false, \"object\": \"zz\"}\n",
          "{\"index\": 1, \"distance\": 1, \"inside\": false, \"object\": \"\", \"x\": 1}\n"}) {
        INFO(bad);
        CHECK_THROWS_AS(blender::parseClearanceResults(bad), InternalError);
    }
}

TEST_CASE("Blender clearance: a path 0.2 from the gallery's east wall", "[blender][clearance]") {
    FLYPATH_SKIP_WITHOUT_BLENDER();
    // As cli_clearance_test.sh's "wall": out to 0.2 from the wall's face (x = 6) and back.
    const CameraPath path =
        pathOver("wall.yaml", test::galleryBlend(), 4,
                 "  - {time: 0, position: [3, 1.5, -4], quaternion: [1, 0, 0, 0]}\n"
                 "  - {time: 1, position: [5.8, 1.5, -4], quaternion: [1, 0, 0, 0]}\n"
                 "  - {time: 2, position: [3, 1.5, -4], quaternion: [1, 0, 0, 0]}\n");
    const ClearanceCurve curve = measure(path, 0.3, 4);
    REQUIRE(curve.samples.size() == 41);
    for (const ClearanceSample& s : curve.samples) {
        const double t = s.point.time;
        const double x = 3 + 2.8 * (t <= 1 ? t : 2 - t);
        INFO("t = " << t);
        CHECK(std::abs(s.distance - std::min(1.5, 6 - x)) < 0.01);  // the wall or the floor
        CHECK_FALSE(s.inside);
        CHECK(s.object == (6 - x < 1.5 ? "wall_east" : "floor"));
    }
    int code = 0;
    const std::string text = report(path, curve, code);
    CHECK(code == 1);
    CHECK(text.find("wall.yaml: clearance below 0.3: frames 4-4 (1.000-1.000 s): nearest surface "
                    "0.2000 at frame 4 (1.000 s), nearest: wall_east; between key 1 (line 7) "
                    "and key 2 (line 8)") != std::string::npos);
}

TEST_CASE("Blender clearance: a path through the gallery's wall is inside it",
          "[blender][clearance]") {
    FLYPATH_SKIP_WITHOUT_BLENDER();
    const CameraPath path =
        pathOver("through.yaml", test::galleryBlend(), 4,
                 "  - {time: 0, position: [4, 1.5, -4], quaternion: [1, 0, 0, 0]}\n"
                 "  - {time: 2, position: [8, 1.5, -4], quaternion: [1, 0, 0, 0]}\n");
    const ClearanceCurve curve = measure(path, 0.1, 4);
    // x = 4 + 2t: inside the wall (6 < x < 6.3) for 1 < t < 1.15; the points on its faces
    // (t = 1 and 1.15) may fall either way.
    int inside = 0;
    for (const ClearanceSample& s : curve.samples) {
        const double t = s.point.time;
        if (std::abs(t - 1) < 1e-9 || std::abs(t - 1.15) < 1e-9)
            continue;
        INFO("t = " << t);
        CHECK(s.inside == (1 < t && t < 1.15));
        inside += s.inside ? 1 : 0;
    }
    CHECK(inside == 2);
    int code = 0;
    CHECK(report(path, curve, code).find("inside an object, nearest: wall_east") !=
          std::string::npos);
    CHECK(code == 1);
}

TEST_CASE("Blender clearance: a keyed ball is met only where it crosses the path",
          "[blender][clearance]") {
    FLYPATH_SKIP_WITHOUT_BLENDER();
    // As cli_clearance_test.sh's "moving": along z through the origin at t = 1 while the
    // ball moves along x through it, its surface 4 sqrt(2) |t - 1| - 0.25 away.
    const CameraPath path =
        pathOver("moving.yaml", clearanceScene("moving"), 10,
                 "  - {time: 0, position: [0, 1, -4], quaternion: [1, 0, 0, 0]}\n"
                 "  - {time: 2, position: [0, 1, 4], quaternion: [1, 0, 0, 0]}\n");
    const ClearanceCurve curve = measure(path, 0.5, 1);
    for (const ClearanceSample& s : curve.samples) {
        const double t = s.point.time;
        const double analytic = 4 * std::sqrt(2.0) * std::abs(t - 1) - 0.25;
        INFO("t = " << t);
        CHECK(s.inside == (analytic < 0.0));  // at t = 1 the camera is at the ball's centre
        if (s.inside) {
            CHECK(s.object == "ball");
        } else if (std::isfinite(s.distance)) {
            CHECK(std::abs(s.distance - analytic) < 0.01);
            CHECK(s.object == "ball");
        } else {  // only where the fan's blind spot may miss it (docs/clearance.md)
            CHECK(analytic + 0.25 > 0.25 / std::sin(radians(13.8)));
        }
    }
    int code = 0;
    const std::string text = report(path, curve, code);
    CHECK(code == 1);
    CHECK(text.find("clearance below 0.5: frames 9-11 (0.900-1.100 s)") != std::string::npos);
    CHECK(text.find("clearance below 0.5", text.find("clearance below 0.5") + 1) ==
          std::string::npos);
    CHECK(text.find("nearest: ball") != std::string::npos);
}

TEST_CASE("Blender clearance: a path in the open passes", "[blender][clearance]") {
    FLYPATH_SKIP_WITHOUT_BLENDER();
    const CameraPath path =
        pathOver("open.yaml", test::galleryBlend(), 4,
                 "  - {time: 0, position: [0, 1.6, -6], quaternion: [1, 0, 0, 0]}\n"
                 "  - {time: 1, position: [1, 1.8, -3], quaternion: [1, 0, 0, 0]}\n");
    int code = -1;
    const std::string text = report(path, measure(path, 0.3, 4), code);
    CHECK(code == 0);
    CHECK(text.find("no frame below 0.3") != std::string::npos);
}

TEST_CASE("Blender clearance: hostile object names come back exactly", "[blender][clearance]") {
    FLYPATH_SKIP_WITHOUT_BLENDER();
    // The second cube's name patched in the file to end in 0xff, which is not UTF-8 (Python
    // cannot set such a name; an old .blend can hold one).
    std::string bytes = readWholeFile(clearanceScene("hostile"));
    const std::size_t at = bytes.find("OBHOSTILE_NAME_X");
    REQUIRE(at != std::string::npos);
    bytes[at + 15] = '\xff';
    const fs::path blend = outputDir() / "hostile_patched.blend";
    writeFileAtomically(blend, bytes);
    // 0.2 from the first cube's -z face, then 0.2 from the second's.
    const CameraPath path =
        pathOver("hostile.yaml", blend, 4,
                 "  - {time: 0, position: [0, 0, -0.7], quaternion: [1, 0, 0, 0]}\n"
                 "  - {time: 1, position: [0, 0, 9.3], quaternion: [1, 0, 0, 0]}\n");
    const ClearanceCurve curve = measure(path, 0.25, 0);
    REQUIRE(curve.samples.size() == 5);
    CHECK(curve.samples.front().object == "cube \"it's\"\\\nline two");
    CHECK(curve.samples.front().distance == Approx(0.2).margin(1e-5));
    CHECK(curve.samples.back().object == "HOSTILE_NAME_\xff");
    CHECK(curve.samples.back().distance == Approx(0.2).margin(1e-5));
    int code = 0;
    const std::string text = report(path, curve, code);
    CHECK(text.find("nearest: \"cube \\\"it's\\\"\\\\\\x0aline two\"; between") !=
          std::string::npos);
    CHECK(text.find("nearest: \"HOSTILE_NAME_\\udcff\"; between") != std::string::npos);
    CHECK(std::count(text.begin(), text.end(), '\n') == 3);  // two runs and the summary
}
