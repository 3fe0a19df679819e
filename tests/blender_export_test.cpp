// flypath export: the files it writes, and round trips through real Blender. One Blender
// process builds the camera three ways (the exported script, Blender's glTF importer and
// its .chan importer) and reads each back per frame with scene.frame_set(f)
// (tests/blender/dump_cameras.py); the poses must be flypath's sampled ones.

#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include "blender/blender_scene.h"
#include "blender/camera_frames.h"
#include "blender_test_support.h"
#include "commands/export_command.h"
#include "export/blender_camera_script.h"
#include "export/chan_file.h"
#include "export/gltf_file.h"
#include "path/path_file.h"
#include "path/sampling.h"
#include "render_test_support.h"
#include "test_support.h"

using namespace flypath;
namespace fs = std::filesystem;

namespace {

const fs::path kRoundTripPath = fs::path(FLYPATH_TEST_DATA_DIR) / "blender" / "roundtrip.yaml";

std::vector<Pose> sampled(double fps) {
    CameraPath path = loadPathFileOrThrow(kRoundTripPath);
    setFrameRate(path, fps);
    return sampleTrack(path, path.orientation);
}

void exportTo(const fs::path& file, ExportFormat format, std::optional<double> fps,
              int frameOffset) {
    ExportOptions options;
    options.pathFile = kRoundTripPath;
    options.output = file;
    options.format = format;
    options.fps = fps;
    options.frameOffset = frameOffset;
    std::ostringstream out, err;
    REQUIRE(runExport(options, out, err) == 0);
}

}  // namespace

TEST_CASE("Blender's frame rate is a whole fps over fps_base", "[blender]") {
    CHECK(blender::blenderFrameRate(24.0).fps == 24);
    CHECK(blender::blenderFrameRate(24.0).fpsBase == 1.0);
    const blender::BlenderFrameRate ntsc = blender::blenderFrameRate(29.97);
    CHECK(ntsc.fps == 30);
    CHECK(ntsc.fps / ntsc.fpsBase == Approx(29.97).epsilon(1e-15));
    CHECK(blender::blenderFrameRate(0.25).fps == 1);
    CHECK(1 / blender::blenderFrameRate(0.25).fpsBase == 0.25);
}

TEST_CASE("export writes one row per frame, offset, in each format", "[blender]") {
    const fs::path dir = test::freshOutputDir("blender_export_files");
    exportTo(dir / "cam.py", ExportFormat::Blender, std::nullopt, 5);
    exportTo(dir / "cam.chan", ExportFormat::Chan, std::nullopt, 5);
    exportTo(dir / "cam.gltf", ExportFormat::Gltf, std::nullopt, 0);
    const std::string script = readWholeFile(dir / "cam.py");
    CHECK(script.find("    (5, 0, -8, 1.6000000000000001, ") != std::string::npos);
    CHECK(script.find("    (29, ") != std::string::npos);  // 25 frames: 5 .. 29
    CHECK(script.find("    (30, ") == std::string::npos);
    const std::vector<std::string> lines = [&] {
        std::vector<std::string> out;
        std::istringstream in(readWholeFile(dir / "cam.chan"));
        for (std::string line; std::getline(in, line);)
            out.push_back(line);
        return out;
    }();
    REQUIRE(lines.size() == 25);
    CHECK(lines.front().rfind("5 0 1.6000000000000001 8 ", 0) == 0);  // z negated: Y-up
    CHECK(lines.back().rfind("29 ", 0) == 0);
    const std::string gltf = readWholeFile(dir / "cam.gltf");
    CHECK(gltf.find("\"interpolation\": \"LINEAR\"") != std::string::npos);
    CHECK(gltf.find("\"count\": 25") != std::string::npos);
}

TEST_CASE("the glTF is valid JSON whatever bytes the path file's name has", "[blender][json]") {
    // issue 15: the name went into the JSON as a Python literal, a \xff byte raw.
    CameraPath path = loadPathFileOrThrow(kRoundTripPath);
    // A quote, a backslash, a control character and a byte that is not UTF-8.
    path.file = std::string("paths/a \"b\" \\c\td\xff.yaml");
    CameraExport camera;
    camera.path = &path;
    camera.poses = sampleTrack(path, path.orientation);
    camera.orientationName = "squad";
    const nlohmann::json doc = nlohmann::json::parse(gltfText(camera));  // throws on invalid JSON
    CHECK(doc["extras"]["flypath"]["path"] == "paths/a \"b\" \\c\td\xEF\xBF\xBD.yaml");
    CHECK(doc["extras"]["flypath"]["orientation"] == "squad");
}

TEST_CASE("export warns that glTF cannot animate the field of view", "[blender]") {
    const fs::path dir = test::freshOutputDir("blender_export_warning");
    ExportOptions options;
    options.pathFile = kRoundTripPath;
    options.output = dir / "cam.gltf";
    options.format = ExportFormat::Gltf;
    std::ostringstream out, err;
    REQUIRE(runExport(options, out, err) == 0);
    CHECK(err.str().find("warning: the field of view animates (it changes by 45 degrees)") !=
          std::string::npos);
    CHECK(err.str().find("ignores fps_base") != std::string::npos);
}

TEST_CASE("exported cameras read back in Blender as flypath's poses", "[blender][blender-run]") {
    FLYPATH_SKIP_WITHOUT_BLENDER();
    const fs::path dir = test::freshOutputDir("blender_roundtrip");
    // The script at 29.97 fps (Blender's fps 30, fps_base 1.001), the others at the
    // path's 12 (the glTF importer uses the scene's whole fps), .chan offset by 3.
    exportTo(dir / "cam.py", ExportFormat::Blender, 29.97, 0);
    exportTo(dir / "cam.gltf", ExportFormat::Gltf, std::nullopt, 0);
    exportTo(dir / "cam.chan", ExportFormat::Chan, std::nullopt, 3);
    const std::vector<Pose> at2997 = sampled(29.97), at12 = sampled(12.0);
    const ExitStatus status = test::runBlender(
        {"--python", test::blenderTestScript("dump_cameras.py").string(), "--", dir.string(), "160",
         "120", "--camera-script", (dir / "cam.py").string(), "--gltf", (dir / "cam.gltf").string(),
         "12", "--chan", (dir / "cam.chan").string(), "12", "3",
         std::to_string(3 + at12.size() - 1)},
        dir / "blender.log");
    INFO("Blender's log: " << (dir / "blender.log").string());
    REQUIRE(status.ok());

    const std::string scene = readWholeFile(dir / "blender-scene.txt");
    INFO(scene);
    CHECK(scene.rfind("fps 30 fps_base 1.00100", 0) == 0);
    CHECK(scene.find("frames 0 59 size 160 120 camera flypath_camera fit HORIZONTAL") !=
          std::string::npos);

    // One Blender run, three checks (a SECTION would run Blender again for each).
    struct Expected {
        const char* csv;
        const std::vector<Pose>* poses;
        int frameOffset;
        bool fovFromFirstFrame;  ///< glTF: core glTF cannot animate the field of view
    };
    for (const Expected& e :
         {Expected{"blender.csv", &at2997, 0, false}, Expected{"gltf.csv", &at12, 0, true},
          Expected{"chan.csv", &at12, 3, false}}) {
        const test::Deviation d =
            test::compareWithCsv(dir / e.csv, *e.poses, e.frameOffset, e.fovFromFirstFrame);
        INFO(e.csv << ": position " << d.position << " of the path's size, angle " << d.angle
                   << " deg, fov " << d.fov << " deg");
        CHECK(d.rows == static_cast<int>(e.poses->size()));
        CHECK(d.position < 1e-5);
        CHECK(d.angle < 1e-3);
        CHECK(d.fov < 1e-3);
        CHECK(d.determinant > 0.999);
        WARN(e.csv << ": position " << d.position << " of the path's size, angle " << d.angle
                   << " deg, fov " << d.fov << " deg");
    }
}
