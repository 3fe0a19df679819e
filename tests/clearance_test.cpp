// `check --clearance`'s parts that need no renderer (path/clearance.h,
// pov/clearance_probe.h): the probe points, the ray fan, the runs below the limit, the
// probe lines read back, and which scenes use time. tests/cli_clearance_test.sh runs
// POV-Ray.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

#include "path/clearance.h"
#include "path/path_file.h"
#include "path/sampling.h"
#include "pov/clearance_probe.h"

using namespace flypath;

namespace {

namespace fs = std::filesystem;

CameraPath straightPath() {
    const PathLoadResult loaded = parsePathText(R"(fps: 4
interpolation: {position: linear, orientation: slerp}
keys:
  - {time: 0, position: [0, 1, 0], quaternion: [1, 0, 0, 0]}
  - {time: 1, position: [4, 1, 0], quaternion: [1, 0, 0, 0]}
  - {time: 2, position: [8, 1, 0], quaternion: [1, 0, 0, 0]}
)",
                                                "straight.yaml");
    REQUIRE(loaded.diagnostics.empty());
    return loaded.path;
}

fs::path writeFile(const std::string& name, const std::string& text) {
    const fs::path dir = fs::path(FLYPATH_TEST_OUTPUT_DIR) / "clearance";
    fs::create_directories(dir);
    std::ofstream(dir / name) << text;
    return dir / name;
}

}  // namespace

TEST_CASE("clearance points fall on every frame and evenly between", "[clearance]") {
    const CameraPath path = straightPath();
    const std::vector<ClearancePoint> points = clearancePoints(path, 3);
    REQUIRE(points.size() == 8 * 4 + 1);  // 9 frames, 3 points between each two
    for (std::size_t i = 0; i < points.size(); ++i) {
        CHECK(points[i].index == i);
        const double k = static_cast<double>(i);
        CHECK(points[i].frame == Approx(k / 4.0));
        CHECK(points[i].time == Approx(k / 16.0));
        CHECK(points[i].position.x == Approx(k / 4.0));  // 4 units a second, linear
    }
    CHECK(points[8].time == frameTime(path, 2));  // frames exactly at frame times
}

TEST_CASE("the probe fan covers the sphere within its measured blind spot", "[clearance]") {
    const std::vector<Vec3> directions = probeDirections(kProbeDirections);
    REQUIRE(directions.size() == 128);
    int up = 0;
    for (const Vec3& d : directions) {
        CHECK(glm::length(d) == Approx(1.0));
        up += d.y > 0.0 ? 1 : 0;
    }
    CHECK(up == 64);  // evenly spread: half above, half below
    // docs/clearance.md quotes this figure: every direction is within 13.8 degrees of a ray.
    const double covering = probeCoveringAngleDegrees(directions, 20000);
    CHECK(covering > 12.0);
    CHECK(covering < 13.8);
}

TEST_CASE("clearance runs name frames, the nearest point and the segment's keys", "[clearance]") {
    const CameraPath path = straightPath();
    std::vector<ClearanceSample> samples;
    for (const ClearancePoint& p : clearancePoints(path, 1)) {
        // A wall at x = 5: the camera passes through it (inside for 5 <= x <= 5.3).
        ClearanceSample s;
        s.point = p;
        s.inside = p.position.x >= 5.0 && p.position.x <= 5.3;
        s.distance =
            s.inside ? 0.0 : std::min(std::abs(5.0 - p.position.x), std::abs(p.position.x - 5.3));
        samples.push_back(s);
    }
    const std::vector<ClearanceRun> runs = clearanceRuns(path, samples, 0.6);
    REQUIRE(runs.size() == 1);
    CHECK(runs[0].inside);
    // Points every half frame (0.5 units): x = 4.5 .. 5.5 are within 0.6 of the wall.
    CHECK(samples[runs[0].first].point.position.x == Approx(4.5));
    CHECK(samples[runs[0].last].point.position.x == Approx(5.5));
    CHECK(runs[0].firstFrame == 4);
    CHECK(runs[0].lastFrame == 6);  // x = 5.5 is halfway from frame 5 to frame 6
    CHECK(runs[0].firstKey == 1);
    CHECK(runs[0].lastKey == 2);
    CHECK(clearanceRuns(path, samples, 0.4).size() == 1);
    std::vector<ClearanceSample> clear = samples;
    for (ClearanceSample& s : clear) {
        s.inside = false;
        s.distance = std::numeric_limits<double>::infinity();
    }
    CHECK(clearanceRuns(path, clear, 100.0).empty());
    CHECK(clearanceCsv(clear).find(",inf,0\n") != std::string::npos);
}

TEST_CASE("a run names the nearest object where the renderer knows it", "[clearance]") {
    const CameraPath path = straightPath();
    std::vector<ClearanceSample> samples;
    for (const ClearancePoint& p : clearancePoints(path, 0)) {
        ClearanceSample s;
        s.point = p;
        s.distance = std::abs(p.position.x - 6.0) + 0.1;
        samples.push_back(s);
    }
    const auto report = [&](const std::string& name) {
        samples[6].object = name;  // x = 6: the nearest point
        std::ostringstream out;
        printClearanceReport(out, path, samples, clearanceRuns(path, samples, 0.2), 0.2, 0);
        return out.str();
    };
    // POV-Ray knows no name: the line is as before.
    CHECK(report("").find("(1.500 s); between key 1") != std::string::npos);
    CHECK(report("Wall 'east'").find("(1.500 s), nearest: Wall 'east'; between key 1") !=
          std::string::npos);
    // A name with a line break or bytes that are not ASCII is quoted and never breaks the line.
    const std::string hostile = report("a\nb\"c\xff");
    CHECK(hostile.find("nearest: \"a\\x0ab\\\"c\\udcff\"; between") != std::string::npos);
    CHECK(std::count(hostile.begin(), hostile.end(), '\n') == 2);
    // The CSV is a contract: its columns do not change.
    CHECK(clearanceCsv(samples).rfind("frame,time,distance,inside\n", 0) == 0);
}

TEST_CASE("probe lines are read back, and nothing else is", "[clearance]") {
    const std::string log =
        "Parsing...\nflypath_clearance 0 0.25 0\n"
        "  flypath_clearance 1 inf 0\nflypath_clearance 2 0.000000000 1\n"
        "flypath_clearance x 1 0\nflypath_clearance 3 -1 0\n"
        "flypath_clearance 4 1.5\nRender statistics\n";
    const std::vector<ProbeResult> results = parseProbeResults(log);
    REQUIRE(results.size() == 3);
    CHECK(results[0].index == 0);
    CHECK(results[0].distance == 0.25);
    CHECK_FALSE(results[0].inside);
    CHECK(std::isinf(results[1].distance));
    CHECK(results[2].inside);
}

TEST_CASE("a scene uses time when its code reads clock or flypath_time", "[clearance]") {
    const auto uses = [](const std::string& text) {
        return sceneUsesTime({writeFile("scene.pov", text)});
    };
    CHECK_FALSE(uses("sphere { 0, 1 }\n// moves with clock? no\n/* clock */ #debug \"clock\"\n"));
    CHECK_FALSE(uses("#ifndef (flypath_frame) camera { location -z } #end\n"));
    CHECK(uses("sphere { <clock, 0, 0>, 1 }\n"));
    CHECK(uses("#declare T = flypath_time;\n"));
    CHECK(uses("#if (frame_number > 2) box { 0, 1 } #end\n"));
    CHECK(uses("#declare F = flypath_frame * 2;\n"));
    CHECK_FALSE(uses("#declare clocks = 3; #declare my_clock = 1;\n"));
    CHECK(sceneUsesTime({fs::path(FLYPATH_TEST_OUTPUT_DIR) / "clearance" / "no-such.pov"}));
    const fs::path source = FLYPATH_SOURCE_DIR;
    CHECK_FALSE(sceneUsesTime({source / "scenes" / "gallery.pov"}));
    CHECK(sceneUsesTime({source / "scenes" / "city.pov"}));
}

TEST_CASE("the probe scene includes the scene as a frame scene does", "[clearance]") {
    std::vector<ClearancePoint> points = clearancePoints(straightPath(), 0);
    points.resize(3);
    const std::string still = clearanceProbeText(points, "gallery.pov", ProbeTiming::Static, 0, 4);
    CHECK(still.find("#declare flypath_frame = 0;\n#declare flypath_time = 0;\n"
                     "#include \"gallery.pov\"\n#ifndef (flypath_geometry)") != std::string::npos);
    CHECK(still.find("#for (I, 0, 2)\n  flypath_probe(0 + I, flypath_probe_points[I])") !=
          std::string::npos);
    const std::string moving =
        clearanceProbeText(points, "city.pov", ProbeTiming::Animated, 0.5, 24);
    CHECK(moving.find("#declare flypath_time = clock;\n"
                      "#declare flypath_frame = (clock - 0.5) * 24;\n") != std::string::npos);
    CHECK(moving.find("flypath_probe(frame_number, flypath_probe_points[frame_number - 0])") !=
          std::string::npos);
}

TEST_CASE("clearance points split into even consecutive runs, one per process", "[clearance]") {
    const std::vector<ClearancePoint> points = clearancePoints(straightPath(), 0);  // 9
    const std::vector<std::vector<ClearancePoint>> runs = splitClearancePoints(points, 2);
    REQUIRE(runs.size() == 2);
    CHECK(runs[0].size() == 4);
    CHECK(runs[1].size() == 5);
    CHECK(runs[1].front().index == 4);
    CHECK(splitClearancePoints(points, 0).size() == 1);
    CHECK(splitClearancePoints(points, 50).size() == 9);
    const std::vector<ClearanceSample> samples = unmeasuredSamples(points);
    REQUIRE(samples.size() == 9);
    CHECK(samples[8].point.index == 8);
    CHECK(samples[8].object.empty());
}
