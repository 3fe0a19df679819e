#pragma once
// Shared by the tests that run Blender: a visible skip when it is absent, one Blender
// process per call (its start-up costs ~3.5 s, so a test runs one and checks many
// frames in it), and the pose comparisons the round trips are held to.

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "core/atomic_file.h"
#include "core/child_process.h"
#include "path/camera_path.h"
#include "rotation/quaternion.h"
#include "test_skip.h"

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

}  // namespace flypath::test
