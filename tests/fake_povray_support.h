#pragma once
// The runner tests that need no real renderer run tests/data/render/fake_povray.sh
// as povray (its header lists the modes); and what every runner test asks of
// OUTDIR and of a render running on another thread.

#include <chrono>
#include <filesystem>
#include <functional>
#include <string>
#include <thread>
#include <vector>

#include "render/render_options.h"
#include "render_test_support.h"
#include "scoped_env.h"

namespace flypath::test {

inline std::filesystem::path fakePovrayProgram() {
    return std::filesystem::path(FLYPATH_TEST_DATA_DIR) / "render" / "fake_povray.sh";
}

/// The fake povray in `mode` for the life of the object: FAKE_POVRAY_MODE,
/// FAKE_POVRAY_IMAGE (what a success copies to +O) and FAKE_POVRAY_MARKER
/// (the file a "once" mode leaves) are set, and restored when it goes, so no
/// case leaks its mode into the next.
class FakePovray {
  public:
    FakePovray(const std::string& mode, const std::filesystem::path& image,
               const std::filesystem::path& marker)
        : mode_("FAKE_POVRAY_MODE", mode),
          image_("FAKE_POVRAY_IMAGE", image.string()),
          marker_("FAKE_POVRAY_MARKER", marker.string()) {}

    /// quietOptions() with the fake as povray.
    RenderOptions options() const {
        RenderOptions options = quietOptions();
        options.povray = fakePovrayProgram().string();
        return options;
    }

  private:
    ScopedEnv mode_;
    ScopedEnv image_;
    ScopedEnv marker_;
};

/// Files in OUTDIR/frames that are not finished frames.
inline std::vector<std::string> frameTemporaries(const std::filesystem::path& outDir) {
    std::vector<std::string> found;
    for (const auto& entry : std::filesystem::directory_iterator(outDir / "frames")) {
        const std::string name = entry.path().filename().string();
        if (name.find(".tmp-") != std::string::npos)
            found.push_back(name);
    }
    return found;
}

/// Asks `done` every `step` until it says true, at most `tries` times: for a
/// test that acts on a render running on another thread. False when it never
/// did (the test then fails on what it waited for, never on time).
inline bool pollUntil(const std::function<bool()>& done,
                      std::chrono::milliseconds step = std::chrono::milliseconds(10),
                      int tries = 1000) {
    for (int i = 0; i < tries; ++i) {
        if (done())
            return true;
        std::this_thread::sleep_for(step);
    }
    return false;
}

}  // namespace flypath::test
