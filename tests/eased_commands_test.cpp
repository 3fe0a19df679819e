// Issue 23's timing reaches every command through the sampling layer: `sample --frames`
// prints the whole sample's rows byte for byte, and `export` and `render` take the eased
// and ramped poses.

#include <catch2/catch.hpp>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

#include "commands/export_command.h"
#include "commands/render_command.h"
#include "commands/sample_command.h"
#include "core/atomic_file.h"
#include "core/number_format.h"
#include "export/chan_file.h"
#include "path/path_file.h"
#include "path/path_report.h"
#include "path/sampling.h"
#include "render_test_support.h"
#include "report/path_motion.h"

using namespace flypath;
namespace fs = std::filesystem;

namespace {

/// A 10 s path at 24 fps (241 frames) with an eased stop at key 1, long turns (so that
/// quaternion signs flip along the way) and a ramped twin under speed: constant.
fs::path writePath(const fs::path& dir, const std::string& name, const std::string& timing,
                   const std::string& ease) {
    const fs::path file = dir / name;
    std::ofstream(file) << "fps: 24\n"
                        << "interpolation: {orientation: squad" << timing << "}\n"
                        << "keys:\n"
                        << "  - time: 0\n    position: [0, 1, -8]\n"
                        << "    euler: {order: YXZ, degrees: [0, 0, 0]}\n"
                        << "  - time: 3\n    position: [4, 2, -4]\n"
                        << "    euler: {order: YXZ, degrees: [150, 10, 0]}\n"
                        << ease << "  - time: 6\n    position: [6, 2, 3]\n"
                        << "    euler: {order: YXZ, degrees: [300, -20, 10]}\n"
                        << "  - time: 10\n    position: [1, 3, 6]\n"
                        << "    euler: {order: YXZ, degrees: [450, 0, 0]}\n";
    return file;
}

std::string sampled(const fs::path& file, const std::string& frames,
                    SampleFormat format = SampleFormat::Csv) {
    SampleOptions options;
    options.pathFile = file;
    options.frames = frames;
    options.format = format;
    std::ostringstream out, err;
    INFO(err.str());
    REQUIRE(runSample(options, out, err) == 0);
    return out.str();
}

/// The header and the rows of frames first .. last of a whole CSV sample.
std::string csvRows(const std::string& whole, int first, int last) {
    std::istringstream in(whole);
    std::string line, kept;
    std::getline(in, line);
    kept = line + "\n";
    for (int frame = 0; std::getline(in, line); ++frame) {
        if (frame >= first && frame <= last)
            kept += line + "\n";
    }
    return kept;
}

}  // namespace

TEST_CASE("sample --frames prints the whole sample's rows byte for byte", "[sample][easing]") {
    const fs::path dir = test::freshOutputDir("sample_frames");
    for (const fs::path& file :
         {writePath(dir, "eased.yaml", "", "    ease: 1\n"),
          writePath(dir, "ramped.yaml", ", speed: constant, accelerate: 2, decelerate: 3", ""),
          fs::path(FLYPATH_SOURCE_DIR) / "paths" / "flythrough.yaml"}) {
        INFO(file.string());
        const std::string whole = sampled(file, "");
        const std::string part = sampled(file, "100-199");
        CHECK(part == csvRows(whole, 100, 199));
        CHECK(std::count(part.begin(), part.end(), '\n') == 101);
        CHECK(sampled(file, "0-240x10,7") == [&] {
            std::string rows = csvRows(whole, 0, 0);
            const std::string all = csvRows(whole, 0, 1 << 30);
            std::istringstream in(all);
            std::string line;
            std::getline(in, line);
            for (int frame = 0; std::getline(in, line); ++frame) {
                if (frame != 0 && (frame == 7 || frame % 10 == 0))
                    rows += line + "\n";
            }
            return rows;
        }());
        // JSON: the same frames, as the whole JSON's lines.
        const std::string json = sampled(file, "100-101", SampleFormat::Json);
        const std::string wholeJson = sampled(file, "", SampleFormat::Json);
        std::istringstream lines(json);
        std::string line;
        for (int i = 0; std::getline(lines, line); ++i) {
            if (line.find("\"frame\":") != std::string::npos) {
                if (line.back() != ',')
                    line += ',';
                CHECK(wholeJson.find(line) != std::string::npos);
            }
        }
    }
    // Render's errors for a bad selection.
    SampleOptions options;
    options.pathFile = writePath(dir, "bad_frames.yaml", "", "");
    options.frames = "300-310";
    std::ostringstream out, err;
    CHECK(runSample(options, out, err) == 2);
    CHECK(out.str().empty());
    CHECK(err.str().find("300") != std::string::npos);
}

TEST_CASE("export and render take the eased poses", "[easing][blender]") {
    const fs::path dir = test::freshOutputDir("eased_commands");
    const fs::path eased = writePath(dir, "eased.yaml", "", "    ease: 1\n");
    const fs::path plain = writePath(dir, "plain.yaml", "", "");
    const CameraPath easedPath = loadPathFileOrThrow(eased);
    const std::vector<Pose> easedPoses = sampleTrack(easedPath, easedPath.orientation);
    const CameraPath plainPath = loadPathFileOrThrow(plain);
    const std::vector<Pose> plainPoses = sampleTrack(plainPath, plainPath.orientation);
    // Frame 60 (2.5 s) is half a second before the stop: the eased camera is further on.
    REQUIRE(glm::length(easedPoses.at(60).position - plainPoses.at(60).position) > 0.1);

    ExportOptions options;
    options.pathFile = eased;
    options.output = dir / "eased.chan";
    options.format = ExportFormat::Chan;
    std::ostringstream out, err;
    REQUIRE(runExport(options, out, err) == 0);
    const std::string written = readWholeFile(dir / "eased.chan");
    CHECK(written == chanText({&easedPath, easedPoses, "squad", 0}));
    CHECK(written != chanText({&easedPath, plainPoses, "squad", 0}));

    const PreparedFrames prepared =
        prepareFrames(eased, dir / "render", std::nullopt, "", "", RenderOptions(), err);
    REQUIRE(prepared.poses.size() == easedPoses.size());
    for (std::size_t i = 0; i < easedPoses.size(); ++i) {
        REQUIRE(prepared.poses[i].position == easedPoses[i].position);
        REQUIRE(prepared.poses[i].orientation == easedPoses[i].orientation);
    }
}

TEST_CASE("check's summary and the report's plots show the easing and the ramps", "[easing]") {
    const fs::path dir = test::freshOutputDir("eased_check");
    const CameraPath eased = loadPathFileOrThrow(writePath(dir, "eased.yaml", "", "    ease: 1\n"));
    std::ostringstream table;
    printPathReport(table, eased, buildPathReport(eased));
    INFO(table.str());
    CHECK(table.str().find("\neasing: key 1 (1); peak speed ") != std::string::npos);
    CHECK(table.str().find(" units/s (") != std::string::npos);

    const CameraPath ramped = loadPathFileOrThrow(
        writePath(dir, "ramped.yaml", ", speed: constant, accelerate: 2, decelerate: 3", ""));
    std::ostringstream rampTable;
    const PathReport report = buildPathReport(ramped);
    printPathReport(rampTable, ramped, report);
    INFO(rampTable.str());
    const std::string vc = fixedNumber(report.length / (10.0 - 2.5), 3);
    CHECK(rampTable.str().find("\nspeed ramps: accelerate 2.000 s, decelerate 3.000 s; cruise "
                               "speed " +
                               vc + " units/s") != std::string::npos);

    // The motion plots' angular speed comes to rest at the eased key (frame 72, 3 s).
    const MotionReport motion = measurePathMotion(eased, {OrientationMode::Squad});
    const std::vector<double>& speed = motion.modes.at(0).angularSpeed;
    const double peak = *std::max_element(speed.begin(), speed.end());
    std::printf("report plot: angular speed at the eased key %.3g deg/s, peak %.4g deg/s\n",
                speed.at(72), peak);
    CHECK(speed.at(72) < 1e-9 * peak);
    CHECK(speed.at(71) < 0.1 * peak);
}
