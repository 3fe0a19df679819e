#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>
#include <OpenImageIO/imageio.h>
#include <catch2/catch.hpp>

#include "core/atomic_file.h"
#include "fake_povray_support.h"
#include "image/frame_sequence.h"
#include "pov/scene_writer.h"
#include "render/manifest.h"
#include "render/render_runner.h"
#include "render/renderer.h"
#include "render_test_support.h"

using namespace flypath;
namespace fs = std::filesystem;

namespace {

RenderReport render(const CameraPath& path, const std::vector<Pose>& poses, const fs::path& dir,
                    const RenderOptions& options, std::string* errors = nullptr) {
    std::ostringstream out;
    std::ostringstream err;
    RenderReport report = renderPath({Renderer::Povray}, path, poses, dir, options, out, err);
    if (errors)
        *errors = err.str();
    return report;
}

bool readsAs(const fs::path& png, int width, int height) {
    auto in = OIIO::ImageInput::open(png.string());
    if (!in) {
        (void)OIIO::geterror();
        return false;
    }
    const bool sizeOk = in->spec().width == width && in->spec().height == height;
    in->close();
    return sizeOk;
}

// A valid 64x48 PNG for the fake povray to hand out.
fs::path fakeImage(const fs::path& dir) {
    const fs::path file = dir / "fake.png";
    OIIO::ImageBuf image(OIIO::ImageSpec(64, 48, 3, OIIO::TypeDesc::UINT8));
    const float grey[3] = {0.5f, 0.5f, 0.5f};
    OIIO::ImageBufAlgo::fill(image, grey);
    REQUIRE(image.write(file.string()));
    return file;
}

/// The fake povray in `mode` while the object lives, handing out fakeImage.
test::FakePovray fakePovray(const fs::path& dir, const std::string& mode) {
    return test::FakePovray(mode, fakeImage(dir), dir / "crashed-once");
}

}  // namespace

TEST_CASE("a tiny path renders, resumes with nothing to do, and re-renders what changed",
          "[render][povray]") {
    FLYPATH_SKIP_WITHOUT_POVRAY();
    const fs::path dir = test::freshOutputDir("runner_resume");
    const fs::path scene = test::copyRenderData("tiny.pov", dir);
    test::copyRenderData("tiny_parts.inc", dir);
    const fs::path out = dir / "out";
    const CameraPath path = test::tinyPath(scene);
    std::vector<Pose> poses = test::tinyPoses(3);

    RenderReport first = render(path, poses, out, test::quietOptions());
    CHECK(first.summaryLine() == "rendered 3, skipped 0, failed 0");
    CHECK(first.exitCode() == ExitCode::Ok);
    for (int frame = 0; frame < 3; ++frame) {
        CHECK(readsAs(out / "frames" / (frameStem(frame) + ".png"), 64, 48));
        CHECK(fs::exists(out / "logs" / (frameStem(frame) + ".log")));
        CHECK(fs::exists(out / "pov" / (frameStem(frame) + ".pov")));
    }
    CHECK(RenderManifest::load(manifestFile(out)).frames().size() == 3);
    CHECK(test::frameTemporaries(out).empty());

    // Steps in sequence (each povray start costs about half a second).
    INFO("a second run renders nothing");
    CHECK(render(path, poses, out, test::quietOptions()).summaryLine() ==
          "rendered 0, skipped 3, failed 0");

    INFO("a changed pose re-renders only its frame");
    poses[1].fov = 50.0;
    RenderReport again = render(path, poses, out, test::quietOptions());
    CHECK(again.summaryLine() == "rendered 1, skipped 2, failed 0");
    CHECK(again.frames[1].outcome == FrameOutcome::Rendered);

    INFO("a missing or damaged frame is rendered again");
    fs::remove(out / "frames" / "frame_0002.png");
    fs::resize_file(out / "frames" / "frame_0000.png", 40);
    again = render(path, poses, out, test::quietOptions());
    CHECK(again.summaryLine() == "rendered 2, skipped 1, failed 0");
    CHECK(again.frames[1].outcome == FrameOutcome::Skipped);

    INFO("another OUTDIR reuses identical frames instead of rendering them");
    RenderOptions reuse = test::quietOptions();
    reuse.reuseFrom = {out};
    const RenderReport reused = render(path, poses, dir / "other", reuse);
    CHECK(reused.reused == 3);
    CHECK(reused.summaryLine() == "rendered 0, skipped 3, failed 0");
    CHECK(readsAs(dir / "other" / "frames" / "frame_0000.png", 64, 48));
    CHECK(RenderManifest::load(manifestFile(dir / "other")).frames().size() == 3);

    INFO("editing an included file changes every frame's hash");
    RenderOptions frame0 = test::quietOptions();
    frame0.frames = {0};
    const std::string before = render(path, poses, out, frame0).frames[0].hash;
    std::ofstream(dir / "tiny_parts.inc", std::ios::app) << "// edited\n";
    again = render(path, poses, out, frame0);
    CHECK(again.summaryLine() == "rendered 1, skipped 0, failed 0");
    CHECK(again.frames[0].hash != before);

    INFO("--force renders the selected frames again");
    RenderOptions forced = test::quietOptions();
    forced.force = true;
    forced.frames = {0};
    again = render(path, poses, out, forced);
    CHECK(again.summaryLine() == "rendered 1, skipped 0, failed 0");
    REQUIRE(again.frames.size() == 1);
    CHECK(again.frames[0].frame == 0);
}

TEST_CASE("flypath's matrix camera renders like POV-Ray's own look_at camera", "[render][povray]") {
    FLYPATH_SKIP_WITHOUT_POVRAY();
    const fs::path dir = test::freshOutputDir("runner_look_at");
    const fs::path scene = fs::path(FLYPATH_TEST_DATA_DIR) / "render" / "tiny.pov";
    Pose pose = test::tinyPoses(3)[2];
    pose.frame = 0;
    FrameJob ours{0, 0.0, frameSceneText(pose, "tiny.pov", 64, 48)};
    std::ostringstream lookAt;
    lookAt.precision(17);
    lookAt << "#version 3.7;\n#declare flypath_frame = 1;\n#include \"tiny.pov\"\n"
           << "camera { perspective location <" << pose.position.x << ", " << pose.position.y
           << ", " << pose.position.z << "> right x*64/48 up y angle 60 look_at <0, 0, 0> }\n";
    FrameJob theirs{1, 0.0, lookAt.str()};

    const RenderRunner runner = povrayRunner({scene, 64, 48}, test::quietOptions());
    std::ostringstream out;
    std::ostringstream err;
    const RenderReport report = runner.run({ours, theirs}, dir, out, err);
    REQUIRE(report.rendered == 2);
    OIIO::ImageBuf a((dir / "frames" / "frame_0000.png").string());
    OIIO::ImageBuf b((dir / "frames" / "frame_0001.png").string());
    const auto comparison = OIIO::ImageBufAlgo::compare(a, b, 1.5f / 255.0f, 0.0f);
    CHECK(comparison.nfail == 0);
    // And the frame shows something: not one flat colour.
    const auto stats = OIIO::ImageBufAlgo::computePixelStats(a);
    CHECK(stats.max[0] - stats.min[0] > 0.2f);
}

TEST_CASE("a scene with a syntax error reports POV-Ray's message, the log and exit code",
          "[render][povray]") {
    FLYPATH_SKIP_WITHOUT_POVRAY();
    const fs::path dir = test::freshOutputDir("runner_syntax_error");
    const CameraPath path =
        test::tinyPath(fs::path(FLYPATH_TEST_DATA_DIR) / "render" / "broken.pov");
    RenderOptions options = test::quietOptions();
    std::ostringstream out;
    std::ostringstream err;
    const RenderReport report =
        renderPath({Renderer::Povray}, path, test::tinyPoses(1), dir, options, out, err);
    CHECK(report.summaryLine() == "rendered 0, skipped 0, failed 1");
    CHECK(report.exitCode() == ExitCode::FramesFailed);
    REQUIRE(report.frames.size() == 1);
    const FrameResult& frame = report.frames[0];
    CHECK(frame.outcome == FrameOutcome::Failed);
    CHECK(frame.exit.code != 0);
    CHECK_THAT(frame.failure, Catch::Contains("povray exit code"));
    REQUIRE_FALSE(frame.errorLines.empty());
    CHECK_THAT(frame.errorLines[0], Catch::Contains("broken.pov' line 5"));
    CHECK_THAT(frame.errorLines[0], Catch::Contains("this_is_not_sdl"));
    CHECK(frame.log == dir / "logs" / "frame_0000.log");
    CHECK(fs::exists(frame.log));
    CHECK_THAT(err.str(), Catch::Contains("frame 0 failed: povray exit code"));
    CHECK_THAT(err.str(), Catch::Contains("frame_0000.log"));
    CHECK_THAT(err.str(), Catch::Contains("line 5"));
    CHECK_FALSE(fs::exists(dir / "frames" / "frame_0000.png"));
    CHECK(test::frameTemporaries(dir).empty());
}

TEST_CASE("a crash by signal is retried once", "[render]") {
    const fs::path dir = test::freshOutputDir("runner_crash");
    const CameraPath path = test::tinyPath(fs::path(FLYPATH_TEST_DATA_DIR) / "render" / "tiny.pov");

    SECTION("a crash once: the retry renders the frame") {
        const RenderReport report =
            render(path, test::tinyPoses(1), dir / "out", fakePovray(dir, "crash-once").options());
        CHECK(report.summaryLine() == "rendered 1, skipped 0, failed 0");
        CHECK(report.frames[0].attempts == 2);
    }
    SECTION("a crash every time: the frame fails after two attempts") {
        std::string errors;
        const RenderReport report = render(path, test::tinyPoses(1), dir / "out",
                                           fakePovray(dir, "crash").options(), &errors);
        CHECK(report.summaryLine() == "rendered 0, skipped 0, failed 1");
        CHECK(report.frames[0].attempts == 2);
        CHECK(report.frames[0].exit.signaled);
        CHECK_THAT(errors, Catch::Contains("killed by signal 11"));
        CHECK(test::frameTemporaries(dir / "out").empty());
    }
}

TEST_CASE("a povray failure that does not blame the scene is tried once more", "[render]") {
    const fs::path dir = test::freshOutputDir("runner_fail");
    const CameraPath path = test::tinyPath(fs::path(FLYPATH_TEST_DATA_DIR) / "render" / "tiny.pov");
    const fs::path logs = dir / "out" / "logs";

    SECTION("exit code 1 once: the second attempt renders the frame, both logs kept") {
        const test::FakePovray fake = fakePovray(dir, "fail-once");
        RenderOptions options = fake.options();
        options.progress = ProgressStyle::Lines;
        std::string errors;
        const RenderReport report = render(path, test::tinyPoses(1), dir / "out", options, &errors);
        CHECK(report.summaryLine() == "rendered 1, skipped 0, failed 0");
        const FrameResult& frame = report.frames[0];
        CHECK(frame.attempts == 2);
        CHECK(frame.firstAttemptFailure == "povray exit code 1");
        CHECK(frame.firstAttemptLog == logs / "frame_0000.attempt1.log");
        CHECK_THAT(errors, Catch::Contains("frame 0: povray exit code 1 with no error in the "
                                           "scene; rendering it once more"));
        CHECK_THAT(errors, Catch::Contains("frame_0000.attempt1.log"));
        CHECK(fs::exists(logs / "frame_0000.log"));
        CHECK_THAT(readWholeFile(logs / "frame_0000.attempt1.log"),
                   Catch::Contains("fake povray gives up"));

        // A later run that needs one attempt drops the stale attempt's log.
        const test::FakePovray fakeAgain = fakePovray(dir, "fail-once");
        RenderOptions again = fakeAgain.options();
        again.force = true;
        CHECK(render(path, test::tinyPoses(1), dir / "out", again).frames[0].attempts == 1);
        CHECK_FALSE(fs::exists(logs / "frame_0000.attempt1.log"));
    }
    SECTION("exit code 1 every time: fails after two attempts, quoting the log's end") {
        std::string errors;
        const RenderReport report = render(path, test::tinyPoses(1), dir / "out",
                                           fakePovray(dir, "fail").options(), &errors);
        CHECK(report.summaryLine() == "rendered 0, skipped 0, failed 1");
        const FrameResult& frame = report.frames[0];
        CHECK(frame.attempts == 2);
        CHECK(frame.failure == "povray exit code 1 (second attempt)");
        REQUIRE_FALSE(frame.errorLines.empty());
        CHECK(frame.errorLines.back() == "log ends: fake povray gives up");
        CHECK_THAT(errors, Catch::Contains("log ends: fake povray gives up"));
        CHECK(test::frameTemporaries(dir / "out").empty());
    }
}

TEST_CASE("a povray that has written its image and only shuts down frees its slot", "[render]") {
    const fs::path dir = test::freshOutputDir("runner_linger");
    const CameraPath path = test::tinyPath(fs::path(FLYPATH_TEST_DATA_DIR) / "render" / "tiny.pov");
    const test::FakePovray fake = fakePovray(dir, "linger");
    RenderOptions options = fake.options();
    options.jobs = 1;
    // Two processes, one frame each: the slot the first frees is what is
    // tested (by default both frames would render in one chunk).
    options.chunkFrames = 1;
    const RenderReport report = render(path, test::tinyPoses(2), dir / "out", options);
    CHECK(report.summaryLine() == "rendered 2, skipped 0, failed 0");
    CHECK_THAT(readWholeFile(dir / "out" / "logs" / "frame_0000.log"),
               Catch::Contains("saw frame_0001 start while shutting down"));
}

TEST_CASE("a frame over its timeout is stopped and fails", "[render]") {
    const fs::path dir = test::freshOutputDir("runner_timeout");
    const CameraPath path = test::tinyPath(fs::path(FLYPATH_TEST_DATA_DIR) / "render" / "tiny.pov");
    const test::FakePovray fake = fakePovray(dir, "hang");
    RenderOptions options = fake.options();
    options.frameTimeoutSeconds = 0.3;
    std::string errors;
    const RenderReport report = render(path, test::tinyPoses(2), dir / "out", options, &errors);
    CHECK(report.summaryLine() == "rendered 0, skipped 0, failed 2");
    CHECK_THAT(errors, Catch::Contains("timed out after 0.3 s"));
    CHECK_FALSE(fs::exists(dir / "out" / "frames" / "frame_0000.png"));
    CHECK(test::frameTemporaries(dir / "out").empty());
}

TEST_CASE("fail-fast stops at the first failure", "[render]") {
    const fs::path dir = test::freshOutputDir("runner_fail_fast");
    const CameraPath path = test::tinyPath(fs::path(FLYPATH_TEST_DATA_DIR) / "render" / "tiny.pov");
    const test::FakePovray fake = fakePovray(dir, "crash");
    RenderOptions options = fake.options();
    options.failFast = true;
    options.jobs = 1;
    const RenderReport report = render(path, test::tinyPoses(4), dir / "out", options);
    CHECK(report.failed == 1);
    CHECK(report.rendered == 0);
    CHECK(report.frames[3].outcome == FrameOutcome::NotRun);
    CHECK(report.exitCode() == ExitCode::FramesFailed);
}

TEST_CASE("SIGTERM stops the children, leaves no partial frame, and the run resumes", "[render]") {
    const fs::path dir = test::freshOutputDir("runner_interrupt");
    const fs::path out = dir / "out";
    const CameraPath path = test::tinyPath(fs::path(FLYPATH_TEST_DATA_DIR) / "render" / "tiny.pov");
    const std::vector<Pose> poses = test::tinyPoses(3);
    // Frame 0 finishes at once; frames 1 and 2 hang with half a frame written.
    const test::FakePovray fake = fakePovray(dir, "hang-after-first");
    RenderOptions options = fake.options();
    options.jobs = 3;
    options.frameTimeoutSeconds = 30;  // ends the run even if the signal is never sent

    // The render runs on a thread of this process and the signal goes to the
    // process, as a user's kill would. (Not a forked child: after fork() in a
    // threaded process only async-signal-safe calls are allowed, and the
    // sanitizers' allocator does deadlock there.)
    ExitCode code = ExitCode::Ok;
    std::thread renderer([&] { code = render(path, poses, out, options).exitCode(); });
    // Wait until both hanging frames have written their partial temporaries.
    test::pollUntil([&] {
        std::error_code ec;
        return fs::exists(out / "frames", ec) && test::frameTemporaries(out).size() == 2 &&
               fs::exists(out / "frames" / "frame_0000.png", ec);
    });
    std::error_code ec;
    const std::size_t partial =
        fs::exists(out / "frames", ec) ? test::frameTemporaries(out).size() : 0;
    if (partial == 2)
        ::kill(::getpid(), SIGTERM);
    renderer.join();
    REQUIRE(partial == 2);
    CHECK(code == ExitCode::Interrupted);
    CHECK(test::frameTemporaries(out).empty());
    CHECK(fs::exists(out / "frames" / "frame_0000.png"));
    CHECK_FALSE(fs::exists(out / "frames" / "frame_0001.png"));
    CHECK_FALSE(fs::exists(out / "frames" / "frame_0002.png"));
    CHECK(RenderManifest::load(manifestFile(out)).frames().size() == 1);

    const RenderReport resumed = render(path, poses, out, fakePovray(dir, "ok").options());
    CHECK(resumed.summaryLine() == "rendered 2, skipped 1, failed 0");
}

TEST_CASE("an interrupt stops 16 children that each take 1 s to exit within 3 s", "[render]") {
    const fs::path dir = test::freshOutputDir("runner_interrupt_many");
    const fs::path out = dir / "out";
    const CameraPath path = test::tinyPath(fs::path(FLYPATH_TEST_DATA_DIR) / "render" / "tiny.pov");
    constexpr int kChildren = 16;
    const test::FakePovray fake = fakePovray(dir, "slow-stop");
    RenderOptions options = fake.options();
    options.jobs = kChildren;
    options.frameTimeoutSeconds = 20;  // ends the run even if the signal is never sent

    ExitCode code = ExitCode::Ok;
    std::thread renderer(
        [&] { code = render(path, test::tinyPoses(kChildren), out, options).exitCode(); });
    // Each fake povray says when its SIGTERM trap is set.
    const auto ready = [&] {
        int count = 0;
        for (const auto& entry : fs::directory_iterator(dir)) {
            if (entry.path().filename().string().rfind("crashed-once.ready-", 0) == 0)
                ++count;
        }
        return count;
    };
    test::pollUntil([&] { return ready() >= kChildren; });
    const int started = ready();
    const auto interrupted = std::chrono::steady_clock::now();
    if (started == kChildren)
        ::kill(::getpid(), SIGTERM);
    renderer.join();
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - interrupted).count();
    REQUIRE(started == kChildren);
    CHECK(code == ExitCode::Interrupted);
    // Signalled together, they exit together after about 1 s; stopped one
    // after another, they would take 16 s. (A bound on correctness, not a
    // benchmark.)
    INFO("the run returned " << seconds << " s after SIGTERM");
    CHECK(seconds < 3.0);
    CHECK(test::frameTemporaries(out).empty());
}
