// The runner against hostile surroundings: scene folders of any name
// (render/povray/povray_library.h), POV-Ray's .pov-state files, a full disk.

#include <catch2/catch.hpp>

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "core/atomic_file.h"
#include "fake_povray_support.h"
#include "image/frame_sequence.h"
#include "render/povray/povray.h"
#include "render/render_runner.h"
#include "render/renderer.h"
#include "render_test_support.h"

using namespace flypath;
namespace fs = std::filesystem;

namespace {

/// Every file in `dir` and below whose name contains `part`.
std::vector<std::string> filesNamed(const fs::path& dir, const std::string& part) {
    std::vector<std::string> found;
    for (const auto& entry : fs::recursive_directory_iterator(dir)) {
        const std::string name = entry.path().filename().string();
        if (name.find(part) != std::string::npos)
            found.push_back(entry.path().string());
    }
    return found;
}

}  // namespace

TEST_CASE("povray gets the scene folder from an INI file instead of +L", "[render]") {
    PovrayFrameCommand command;
    command.sceneFile = "pov/frame_0000.pov";
    command.outputFile = "frames/frame_0000.png";
    command.includeDir = "/home/me/my scenes/it's $(here)";
    // flypath emit's render.sh: +L as before.
    const std::vector<std::string> plain = povrayArguments(command);
    CHECK(std::count(plain.begin(), plain.end(), "+L/home/me/my scenes/it's $(here)") == 1);
    command.libraryIni = "pov/povray.tmp-1.ini";
    const std::vector<std::string> args = povrayArguments(command);
    CHECK(std::count(args.begin(), args.end(), "pov/povray.tmp-1.ini") == 1);
    CHECK(std::none_of(args.begin(), args.end(),
                       [](const std::string& a) { return a.rfind("+L", 0) == 0; }));
    // The hash sees no folder whichever way it is passed: the folder's files are
    // hashed by content and relative name instead (portable hashes, issue 14).
    const std::vector<std::string> hashed = povrayImageOptions(command);
    CHECK(std::none_of(hashed.begin(), hashed.end(),
                       [](const std::string& a) { return a.rfind("+L", 0) == 0; }));
    CHECK(povrayLibraryIniText(command.includeDir)
              .find("Library_Path=\"/home/me/my scenes/it's $(here)\"\n") != std::string::npos);
    CHECK(povrayIniCanName("/a b/c;d#e=f\\g"));
    CHECK_FALSE(povrayIniCanName("/a\"b"));
    CHECK_FALSE(povrayIniCanName("/caf\xc3\xa9"));
    CHECK_FALSE(povrayIniCanName("/a\nb"));
}

TEST_CASE("a scene folder of any name renders: spaces, quotes, $(, semicolons, #, non-ASCII",
          "[render][povray]") {
    FLYPATH_SKIP_WITHOUT_POVRAY();
    const fs::path dir = test::freshOutputDir("render_hardening_test/folders");
    const std::vector<std::string> folders = {"my scenes", "it's $(touch owned)", "a;b#c",
                                              "caf\xc3\xa9 \"quoted\""};
    for (const std::string& name : folders) {
        INFO(name);
        const fs::path scenes = dir / name;
        fs::create_directories(scenes);
        test::copyRenderData("tiny_parts.inc", scenes);  // reached through the library path
        const fs::path scene = test::copyRenderData("tiny.pov", scenes);
        const fs::path outDir = dir / "out";
        std::ostringstream out;
        std::ostringstream err;
        RenderOptions options = test::quietOptions();
        options.force = true;
        const RenderReport report = renderPath({Renderer::Povray}, test::tinyPath(scene),
                                               test::tinyPoses(1), outDir, options, out, err);
        INFO(err.str());
        INFO(tryReadWholeFile(outDir / "logs" / "frame_0000.log").value_or(""));
        CHECK(report.summaryLine() == "rendered 1, skipped 0, failed 0");
        // The run's INI file and link are gone with it.
        CHECK(filesNamed(outDir, ".tmp-").empty());
    }
    CHECK_FALSE(fs::exists(dir / "out" / "owned"));
}

TEST_CASE("an error in a scene reached through the link names the real folder",
          "[render][povray]") {
    FLYPATH_SKIP_WITHOUT_POVRAY();
    const fs::path dir = test::freshOutputDir("render_hardening_test/link_errors");
    const fs::path scenes = dir / "sc\xc3\xa8nes";
    fs::create_directories(scenes);
    const fs::path scene = test::copyRenderData("broken.pov", scenes);
    std::ostringstream out;
    std::ostringstream err;
    const RenderReport report =
        renderPath({Renderer::Povray}, test::tinyPath(scene), test::tinyPoses(1), dir / "out",
                   test::quietOptions(), out, err);
    REQUIRE(report.failed == 1);
    const FrameResult& frame = report.frames.front();
    REQUIRE_FALSE(frame.errorLines.empty());
    INFO(frame.errorLines.front());
    CHECK(frame.errorLines.front().find("File '" + scene.string() + "' line 5") !=
          std::string::npos);
}

namespace {

/// The fake povray in `mode` while the object lives (its images are empty).
test::FakePovray fakePovray(const fs::path& dir, const std::string& mode) {
    return test::FakePovray(mode, "/dev/null", dir / "marker");
}

/// A pid that no process has: a child that has exited and been reaped.
pid_t deadPid() {
    const pid_t pid = ::fork();
    if (pid == 0)
        ::_exit(0);
    int ignored = 0;
    ::waitpid(pid, &ignored, 0);
    return pid;
}

}  // namespace

TEST_CASE("POV-Ray's .pov-state files go with a frame's other temporaries", "[render]") {
    const fs::path dir = test::freshOutputDir("render_hardening_test/pov_state");
    const fs::path scene = test::copyRenderData("tiny.pov", dir);
    std::ostringstream out;
    std::ostringstream err;

    SECTION("on --timeout") {
        const test::FakePovray fake = fakePovray(dir, "hang-with-state");
        RenderOptions options = fake.options();
        options.frameTimeoutSeconds = 0.3;
        const RenderReport report = renderPath({Renderer::Povray}, test::tinyPath(scene),
                                               test::tinyPoses(2), dir / "out", options, out, err);
        CHECK(report.failed == 2);
    }
    SECTION("on a failure (after the second attempt)") {
        const RenderReport report =
            renderPath({Renderer::Povray}, test::tinyPath(scene), test::tinyPoses(2), dir / "out",
                       fakePovray(dir, "fail-with-state").options(), out, err);
        CHECK(report.failed == 2);
    }
    INFO(err.str());
    CHECK(filesNamed(dir / "out" / "frames", ".pov-state").empty());
    CHECK(filesNamed(dir / "out" / "frames", ".tmp-").empty());
}

TEST_CASE("stale .pov-state files of a run that no longer exists are removed at the start",
          "[render]") {
    const fs::path dir = test::freshOutputDir("render_hardening_test/stale_state");
    const fs::path scene = test::copyRenderData("tiny.pov", dir);
    const fs::path frames = dir / "out" / "frames";
    fs::create_directories(frames);
    const std::string dead = std::to_string(deadPid());
    const std::string machine = "-" + processMachineId();
    const fs::path stale = frames / ("frame_0001.tmp-" + dead + machine + ".pov-state");
    const fs::path live =
        frames / ("frame_0001.tmp-" + std::to_string(::getppid()) + machine + ".pov-state");
    // Not named as flypath names them, even with a dead process's temporary mark.
    const fs::path user = frames / "notes.pov-state";
    const fs::path userTmp = frames / ("notes.tmp-" + dead + machine + ".pov-state");
    const fs::path staleImage = frames / ("frame_0002.tmp-" + dead + machine + ".png");
    for (const fs::path& file : {stale, live, user, userTmp, staleImage})
        std::ofstream(file) << "state";
    std::ostringstream out;
    std::ostringstream err;
    renderPath({Renderer::Povray}, test::tinyPath(scene), test::tinyPoses(1), dir / "out",
               fakePovray(dir, "fail").options(), out, err);
    CHECK_FALSE(fs::exists(stale));
    CHECK_FALSE(fs::exists(staleImage));
    CHECK(fs::exists(live));  // another live process's (the test's parent)
    CHECK(fs::exists(user));
    CHECK(fs::exists(userTmp));
}
