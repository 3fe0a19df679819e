#pragma once
// Shared by the tests that run POV-Ray: a visible skip when it is absent, a
// fresh output folder in the build tree, and a hand-built tiny path.

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "core/child_process.h"
#include "image/frame_sequence.h"
#include "path/camera_path.h"
#include "render/render_options.h"
#include "rotation/quaternion.h"
#include "test_skip.h"

namespace flypath::test {

inline bool povrayAvailable() {
    return findOnPath("povray").has_value();
}

/// Ends the running case as skipped when povray is not installed (test_skip.h).
#define FLYPATH_SKIP_WITHOUT_POVRAY()                                 \
    FLYPATH_SKIP_UNLESS(::flypath::test::povrayAvailable(), "povray", \
                        "apt-get install povray povray-includes")

/// An empty folder under the build tree's test output.
inline std::filesystem::path freshOutputDir(const std::string& name) {
    const std::filesystem::path dir = std::filesystem::path(FLYPATH_TEST_OUTPUT_DIR) / name;
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    return dir;
}

/// Copies tests/data/render/<file> into `dir` (so a test may edit it).
inline std::filesystem::path copyRenderData(const std::string& file,
                                            const std::filesystem::path& dir) {
    const std::filesystem::path target = dir / file;
    std::filesystem::copy_file(std::filesystem::path(FLYPATH_TEST_DATA_DIR) / "render" / file,
                               target, std::filesystem::copy_options::overwrite_existing);
    return target;
}

/// Render options for tests: no progress output, two processes, and
/// OpenImageIO's read-back as the frame check.
inline RenderOptions quietOptions() {
    RenderOptions options;
    options.progress = ProgressStyle::Quiet;
    options.jobs = 2;
    options.frameCheck = imageReadsBack;
    return options;
}

/// A path over `scene` at 64x48 with `count` frames at 24 fps, the camera
/// circling the origin and looking at it.
inline CameraPath tinyPath(const std::filesystem::path& scene) {
    CameraPath path;
    path.scene = scene;
    path.width = 64;
    path.height = 48;
    path.fps = 24.0;
    return path;
}

inline std::vector<Pose> tinyPoses(int count) {
    std::vector<Pose> poses;
    for (int i = 0; i < count; ++i) {
        Pose pose;
        pose.frame = i;
        pose.time = i / 24.0;
        const double angle = 0.3 * i;
        pose.position = Vec3(6.0 * std::sin(angle), 1.0, -6.0 * std::cos(angle));
        pose.orientation = lookRotation(-pose.position, Vec3(0.0, 1.0, 0.0));
        pose.fov = 60.0;
        poses.push_back(pose);
    }
    return poses;
}

}  // namespace flypath::test
