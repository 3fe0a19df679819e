#include <cmath>
#include <cstdlib>
#include <fstream>
#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include "pov/scene_dependencies.h"
#include "pov/scene_writer.h"
#include "render_test_support.h"
#include "rotation/quaternion.h"

using namespace flypath;

namespace {

// The twelve numbers of the `matrix <...>` in a camera block.
std::vector<double> matrixNumbers(const std::string& camera) {
    const size_t start = camera.find("matrix <");
    REQUIRE(start != std::string::npos);
    const char* p = camera.c_str() + start + 8;
    std::vector<double> numbers;
    for (int i = 0; i < 12; ++i) {
        char* end = nullptr;
        numbers.push_back(std::strtod(p, &end));
        REQUIRE(end != p);
        p = end;
        while (*p == ',' || *p == ' ' || *p == '\n')
            ++p;
    }
    CHECK(*p == '>');
    return numbers;
}

}  // namespace

TEST_CASE("frame stems have at least four digits", "[pov]") {
    CHECK(frameStem(0) == "frame_0000");
    CHECK(frameStem(7) == "frame_0007");
    CHECK(frameStem(1234) == "frame_1234");
    CHECK(frameStem(12345) == "frame_12345");
}

TEST_CASE("the identity pose emits an exact camera", "[pov]") {
    Pose pose;
    pose.position = Vec3(1.5, 2.0, -3.25);
    pose.fov = 60.0;
    CHECK(cameraText(pose, 320, 240) ==
          "camera {\n"
          "  perspective\n"
          "  location <0, 0, 0>\n"
          "  right x*320/240\n"
          "  up y\n"
          "  angle 60\n"
          "  matrix <1, 0, 0,\n"
          "          0, 1, 0,\n"
          "          0, 0, 1,\n"
          "          1.5, 2, -3.25>\n"
          "}\n");
}

TEST_CASE("matrix rows are the world images of the camera axes", "[pov]") {
    // A quarter turn about +y, POV-Ray's `rotate <0, 90, 0>`: +z (forward) goes to +x.
    Pose pose;
    pose.orientation = quatFromAxisAngle(Vec3(0.0, 1.0, 0.0), kPi / 2.0);
    const std::vector<double> m = matrixNumbers(cameraText(pose, 64, 48));
    const Vec3 right(m[0], m[1], m[2]);
    const Vec3 up(m[3], m[4], m[5]);
    const Vec3 forward(m[6], m[7], m[8]);
    CHECK(glm::length(right - Vec3(0.0, 0.0, -1.0)) < 1e-15);
    CHECK(glm::length(up - Vec3(0.0, 1.0, 0.0)) < 1e-15);
    CHECK(glm::length(forward - Vec3(1.0, 0.0, 0.0)) < 1e-15);
}

TEST_CASE("a composed turn's matrix rows match axes rotated by hand", "[pov]") {
    // Pitch 50 degrees about x, then yaw 30 degrees about y (world axes). By
    // hand, Rx(a) maps y to (0, cos a, sin a) and z to (0, -sin a, cos a);
    // Ry(b) maps (x, y, z) to (x cos b + z sin b, y, -x sin b + z cos b).
    const double a = radians(50.0), b = radians(30.0);
    Pose pose;
    pose.orientation =
        quatFromAxisAngle(Vec3(0.0, 1.0, 0.0), b) * quatFromAxisAngle(Vec3(1.0, 0.0, 0.0), a);
    pose.position = Vec3(2.0, -1.0, 0.5);
    const std::vector<double> m = matrixNumbers(cameraText(pose, 64, 48));
    const Vec3 right(std::cos(b), 0.0, -std::sin(b));
    const Vec3 up(std::sin(b) * std::sin(a), std::cos(a), std::cos(b) * std::sin(a));
    const Vec3 forward(std::sin(b) * std::cos(a), -std::sin(a), std::cos(b) * std::cos(a));
    const Vec3 rows[4] = {right, up, forward, pose.position};
    for (std::size_t row = 0; row < 4; ++row) {
        for (std::size_t c = 0; c < 3; ++c) {
            INFO("matrix row " << row << ", column " << c);
            CHECK(m[row * 3 + c] == Approx(rows[row][static_cast<int>(c)]).margin(1e-15));
        }
    }
}

// A round trip, not a derivation (the two cases above derive the layout): the
// numbers written with %.17g parse back to exactly toMatrix's doubles.
TEST_CASE("the emitted matrix round-trips toMatrix's numbers exactly", "[pov]") {
    Pose pose;
    pose.orientation = normalize(Quat(0.9, 0.1, -0.37, 0.2));
    pose.position = Vec3(0.1, -1.0 / 3.0, 1e-7);
    const std::vector<double> m = matrixNumbers(cameraText(pose, 64, 48));
    const Mat3 expected = toMatrix(pose.orientation);
    for (int axis = 0; axis < 3; ++axis) {
        for (int c = 0; c < 3; ++c)
            CHECK(m[static_cast<size_t>(axis * 3 + c)] == expected[axis][c]);
    }
    CHECK(m[9] == pose.position.x);
    CHECK(m[10] == pose.position.y);
    CHECK(m[11] == pose.position.z);
}

TEST_CASE("a frame scene declares the frame, includes the scene, then the camera", "[pov]") {
    Pose pose;
    pose.frame = 3;
    pose.time = 0.125;
    pose.fov = 45.5;
    const std::string text = frameSceneText(pose, "gallery.pov", 96, 72);
    const size_t version = text.find("#version 3.7;\n");
    const size_t frame = text.find("#declare flypath_frame = 3;\n");
    const size_t time = text.find("#declare flypath_time = 0.125;\n");
    const size_t include = text.find("#include \"gallery.pov\"\n");
    const size_t camera = text.find("camera {");
    REQUIRE(version != std::string::npos);
    REQUIRE(frame != std::string::npos);
    REQUIRE(time != std::string::npos);
    REQUIRE(include != std::string::npos);
    REQUIRE(camera != std::string::npos);
    CHECK(version < frame);
    CHECK(frame < include);
    CHECK(time < include);
    CHECK(include < camera);  // the last camera wins in POV-Ray
    CHECK(text.find("right x*96/72") != std::string::npos);
    CHECK(text.find("angle 45.5") != std::string::npos);
}

TEST_CASE("writeFrameScene writes OUTDIR/pov/frame_NNNN.pov", "[pov]") {
    const auto dir = test::freshOutputDir("scene_writer");
    Pose pose;
    pose.frame = 12;
    const auto file = writeFrameScene(dir, pose, "tiny.pov", 64, 48);
    CHECK(file == dir / "pov" / "frame_0012.pov");
    REQUIRE(std::filesystem::exists(file));
    CHECK(std::filesystem::file_size(file) == frameSceneText(pose, "tiny.pov", 64, 48).size());
}

TEST_CASE("scene dependencies follow #include through the scene folder and library", "[pov]") {
    const std::filesystem::path data = std::filesystem::path(FLYPATH_TEST_DATA_DIR) / "render";
    const std::filesystem::path library =
        std::filesystem::path(FLYPATH_TEST_OUTPUT_DIR) / "scene_dependencies_library";
    std::filesystem::create_directories(library);
    {
        std::ofstream colors(library / "colors.inc");
        colors << "// a stand-in for the standard colors.inc\n#declare Red = rgb <1,0,0>;\n";
    }
    const auto deps = sceneDependencies(data / "tiny.pov", {library});
    REQUIRE(deps.size() == 3);
    CHECK(deps[0].filename() == "tiny.pov");
    CHECK(deps[1] == (library / "colors.inc").lexically_normal());
    CHECK(deps[2].filename() == "tiny_parts.inc");
}

TEST_CASE("dependencies are hashed under names that do not depend on the mount point", "[pov]") {
    const std::vector<std::filesystem::path> library = {"/usr/share/povray-3.7",
                                                        "/usr/share/povray-3.7/include"};
    for (const std::filesystem::path& root :
         {std::filesystem::path("/mnt/a/job"), std::filesystem::path("/scratch/b c/job")}) {
        INFO(root);
        const std::filesystem::path scene = root / "scenes/gallery.pov";
        CHECK(portableDependencyName(scene, scene, library) == "gallery.pov");
        CHECK(portableDependencyName(root / "scenes/inc/parts.inc", scene, library) ==
              "inc/parts.inc");
        CHECK(portableDependencyName(root / "textures/wood.png", scene, library) ==
              "../textures/wood.png");
        CHECK(portableDependencyName("/usr/share/povray-3.7/include/colors.inc", scene, library) ==
              "<library>/colors.inc");
    }
}
