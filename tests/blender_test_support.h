#pragma once
// Shared by the tests that run Blender: a visible skip when it is absent, one Blender
// process per call (its start-up costs ~3.5 s, so a test runs one and checks many
// frames in it), and the pose comparisons the round trips are held to.

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include "core/atomic_file.h"
#include "core/child_process.h"
#include "path/camera_path.h"
#include "rotation/quaternion.h"
#include "test_skip.h"
#include "test_support.h"

namespace flypath::test {

inline bool blenderAvailable() {
    return findOnPath("blender").has_value();
}

#define FLYPATH_SKIP_WITHOUT_BLENDER() \
    FLYPATH_SKIP_UNLESS(::flypath::test::blenderAvailable(), "blender", "apt-get install blender")

/// tests/blender/NAME (the Python scripts the tests run inside Blender).
inline std::filesystem::path blenderTestScript(const std::string& name) {
    return std::filesystem::path(FLYPATH_SOURCE_DIR) / "tests" / "blender" / name;
}

/// Runs `blender -b --factory-startup ARGS...` with its output in `log`; the exit status.
/// Blender prints EGL errors on stderr when headless and then works: only the status counts.
inline ExitStatus runBlender(const std::vector<std::string>& args,
                             const std::filesystem::path& log) {
    ChildProcess::Spec spec;
    spec.argv = {"blender", "-b", "--factory-startup"};
    spec.argv.insert(spec.argv.end(), args.begin(), args.end());
    spec.outputFile = log;
    ChildProcess child(spec);
    child.wait();
    return child.status();
}

/// build/.../tests/output/blender/NAME: a .blend built by scenes/SCRIPT, run as
/// `blender -b --factory-startup --python scenes/SCRIPT -- INPUTS... OUT.blend`, when missing
/// or older than the script or an input (one Blender run, ~3.5 s). Written under a
/// temporary name and renamed, so concurrent tests never read half a file. Throws when
/// Blender fails.
inline std::filesystem::path blendFromScript(const std::string& name, const std::string& script,
                                             const std::vector<std::filesystem::path>& inputs) {
    namespace fs = std::filesystem;
    const fs::path source = fs::path(FLYPATH_SOURCE_DIR) / "scenes" / script;
    const fs::path dir = fs::path(FLYPATH_TEST_OUTPUT_DIR) / "blender";
    const fs::path blend = dir / name;
    const fs::path log = dir / (blend.stem().string() + "_blend.log");
    fs::create_directories(dir);
    bool fresh = fs::exists(blend) && fs::last_write_time(blend) > fs::last_write_time(source);
    for (const fs::path& input : inputs)
        fresh = fresh && fs::last_write_time(blend) > fs::last_write_time(input);
    if (fresh)
        return blend;
    const fs::path temporary = temporaryFileKeepingExtension(blend);
    std::vector<std::string> args{"--python", source.string(), "--"};
    for (const fs::path& input : inputs)
        args.push_back(input.string());
    args.push_back(temporary.string());
    const ExitStatus status = runBlender(args, log);
    if (!status.ok() || !fs::exists(temporary))
        throw std::runtime_error("scenes/" + script + " failed: " + status.describe() + ", see " +
                                 log.string());
    fs::rename(temporary, blend);
    return blend;
}

/// scenes/markers.pov's balls as a Blender scene (scenes/markers_blend.py).
inline std::filesystem::path markersBlend() {
    return blendFromScript("markers.blend", "markers_blend.py",
                           {std::filesystem::path(FLYPATH_SOURCE_DIR) / "scenes" / "markers.pov"});
}

/// The gallery as a Blender scene (scenes/gallery_blend.py).
inline std::filesystem::path galleryBlend() {
    return blendFromScript("gallery.blend", "gallery_blend.py", {});
}

/// The diagonal of the box around the poses' positions: the "path size" tolerances scale with.
inline double pathSize(const std::vector<Pose>& poses) {
    Vec3 low(1e300), high(-1e300);
    for (const Pose& p : poses) {
        low = glm::min(low, p.position);
        high = glm::max(high, p.position);
    }
    return glm::length(high - low);
}

/// The angle in degrees between two rotation matrices, accurate at small angles:
/// |A - B|_F = 2 sqrt(2) sin(angle / 2) for rotations.
inline double matrixAngleDegrees(const Mat3& a, const Mat3& b) {
    double squares = 0.0;
    for (int c = 0; c < 3; ++c)
        for (int r = 0; r < 3; ++r)
            squares += (a[c][r] - b[c][r]) * (a[c][r] - b[c][r]);
    return degrees(2.0 * std::asin(std::min(1.0, std::sqrt(squares) / (2.0 * std::sqrt(2.0)))));
}

/// The largest differences between Blender's per-frame poses (a camera_csv.py CSV, in
/// POV-Ray's frame) and flypath's: CSV frame f against poses[f - frameOffset].
struct Deviation {
    int rows = 0;
    double position = 0.0;     ///< largest distance, over the path size
    double angle = 0.0;        ///< degrees
    double fov = 0.0;          ///< degrees
    double determinant = 1.0;  ///< smallest: a mirrored camera shows as -1
};

inline Deviation compareWithCsv(const std::filesystem::path& csv, const std::vector<Pose>& poses,
                                int frameOffset, bool fovFromFirstFrame) {
    Deviation d;
    const double size = pathSize(poses);
    for (const std::vector<std::string>& row : readCsv(csv.string())) {
        REQUIRE(row.size() == 14);
        std::vector<double> v;
        for (const std::string& field : row)
            v.push_back(std::stod(field));
        const int frame = static_cast<int>(v[0]) - frameOffset;
        REQUIRE(frame >= 0);
        REQUIRE(frame < static_cast<int>(poses.size()));
        const Pose& pose = poses[frame];
        const Mat3 blender(Vec3(v[4], v[5], v[6]), Vec3(v[7], v[8], v[9]),
                           Vec3(v[10], v[11], v[12]));
        d.position =
            std::max(d.position, glm::length(Vec3(v[1], v[2], v[3]) - pose.position) / size);
        d.angle = std::max(d.angle, matrixAngleDegrees(blender, toMatrix(pose.orientation)));
        const double fov = fovFromFirstFrame ? poses.front().fov : pose.fov;
        d.fov = std::max(d.fov, std::abs(v[13] - fov));
        d.determinant = std::min(d.determinant, glm::determinant(blender));
        ++d.rows;
    }
    return d;
}

}  // namespace flypath::test
