// flypath import with real Blender: tests/blender/make_cameras.py builds two animated
// cameras and writes their own per-frame poses; the imported paths, sampled by flypath,
// must match them where a path can carry the animation (LINEAR Euler keys under
// `orientation: euler`, every frame under --every-frame), and where it cannot, the
// warning must say so with the deviation the test measures itself.

#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include "blender_test_support.h"
#include "commands/import_command.h"
#include "path/path_file.h"
#include "path/sampling.h"
#include "render_test_support.h"

using namespace flypath;
namespace fs = std::filesystem;

namespace {

struct Imported {
    std::string out, err;
    CameraPath path;
    std::vector<Pose> poses;
};

Imported import(const fs::path& blend, const std::string& camera, bool everyFrame,
                const fs::path& yaml) {
    ImportOptions options;
    options.scene = blend;
    options.camera = camera;
    options.everyFrame = everyFrame;
    options.output = yaml;
    std::ostringstream out, err;
    REQUIRE(runImport(options, out, err) == 0);
    Imported result{out.str(), err.str(), loadPathFileOrThrow(yaml), {}};
    result.poses = sampleTrack(result.path, result.path.orientation);
    return result;
}

// The number after `label` in `text` (the warning's "rotation 12.9 degrees").
double numberAfter(const std::string& text, const std::string& label) {
    const std::size_t at = text.find(label);
    REQUIRE(at != std::string::npos);
    return std::strtod(text.c_str() + at + label.size(), nullptr);
}

}  // namespace

TEST_CASE("flypath import reads Blender cameras into paths", "[blender][blender-run]") {
    FLYPATH_SKIP_WITHOUT_BLENDER();
    const fs::path dir = test::freshOutputDir("blender_import");
    const fs::path blend = dir / "cameras.blend";
    const ExitStatus built =
        test::runBlender({"--python", test::blenderTestScript("make_cameras.py").string(), "--",
                          blend.string(), dir.string()},
                         dir / "make_cameras.log");
    INFO("Blender's log: " << (dir / "make_cameras.log").string());
    REQUIRE(built.ok());

    // The scene's camera: LINEAR XYZ Euler keys, carried exactly by `orientation: euler`
    // in flypath's YZX order. Blender frame 1 is flypath frame 0.
    const Imported euler = import(blend, "", false, dir / "euler.yaml");
    INFO(euler.out << euler.err);
    CHECK(euler.out.find("camera 'euler_cam', 4 keys, orientation euler") != std::string::npos);
    CHECK(euler.err.empty());
    CHECK(euler.path.fps == 25.0);
    CHECK(euler.path.width == 200);
    CHECK(euler.path.position == PositionMode::Linear);
    CHECK(euler.poses.size() == 48);
    const test::Deviation e = test::compareWithCsv(dir / "euler_cam.csv", euler.poses, 1, false);
    CHECK(e.rows == 48);
    CHECK(e.position < 1e-5);
    CHECK(e.angle < 1e-3);
    CHECK(e.fov < 1e-3);
    WARN("euler_cam: position " << e.position << " of the size, angle " << e.angle << " deg, fov "
                                << e.fov << " deg");

    // Bezier quaternion keys and a keyed lens: warned, with the deviation measured.
    const Imported bezier = import(blend, "bezier_cam", false, dir / "bezier.yaml");
    INFO(bezier.err);
    CHECK(bezier.err.find("quaternion keys are BEZIER") != std::string::npos);
    CHECK(bezier.err.find("the lens is keyed (BEZIER)") != std::string::npos);
    const test::Deviation b = test::compareWithCsv(dir / "bezier_cam.csv", bezier.poses, 1, false);
    CHECK(b.angle > 1e-3);  // the warning is about something real
    CHECK(numberAfter(bezier.err, "rotation ") == Approx(b.angle).epsilon(0.01));
    CHECK(numberAfter(bezier.err, "fov ") == Approx(b.fov).epsilon(0.01));
    WARN("bezier_cam with keys at its keyframes: " << bezier.err);

    // --every-frame: one key per frame, exact under slerp and linear.
    const Imported every = import(blend, "bezier_cam", true, dir / "every.yaml");
    INFO(every.err);
    CHECK(every.path.keys.size() == 40);
    CHECK(every.err.empty());
    const test::Deviation f = test::compareWithCsv(dir / "bezier_cam.csv", every.poses, 1, false);
    CHECK(f.rows == 40);
    CHECK(f.position < 1e-5);
    CHECK(f.angle < 1e-3);
    CHECK(f.fov < 1e-3);

    // A camera that is not there: exit 2 naming the ones that are.
    ImportOptions missing;
    missing.scene = blend;
    missing.camera = "no_such_camera";
    missing.output = dir / "missing.yaml";
    std::ostringstream out, err;
    try {
        runImport(missing, out, err);
        FAIL("no error for a missing camera");
    } catch (const Error& error) {
        CHECK(error.code() == ExitCode::BadInput);
        CHECK(std::string(error.what()).find("cameras: bezier_cam, euler_cam") !=
              std::string::npos);
    }
    CHECK_FALSE(fs::exists(dir / "missing.yaml"));
}

TEST_CASE("flypath import without Blender exits 4 with the install command", "[blender]") {
    const fs::path dir = test::freshOutputDir("blender_import_missing");
    writeFileAtomically(dir / "scene.blend", "not read");
    ImportOptions options;
    options.scene = dir / "scene.blend";
    options.output = dir / "out.yaml";
    options.blender = (dir / "no-blender-here").string();
    std::ostringstream out, err;
    try {
        runImport(options, out, err);
        FAIL("no error without Blender");
    } catch (const Error& error) {
        CHECK(error.code() == ExitCode::ToolMissing);
        CHECK(std::string(error.what()).find("apt-get install blender") != std::string::npos);
    }
}
