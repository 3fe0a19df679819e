// Several frames per process (render/render_backend.h, render/povray/povray_backend.h):
// chunk formation, the driver scene, and what happens to a chunk's frames
// when its povray fails or is killed in the middle.
#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>
#include <catch2/catch.hpp>

#include "core/atomic_file.h"
#include "fake_povray_support.h"
#include "image/frame_sequence.h"
#include "pov/scene_writer.h"
#include "render/chunk_size.h"
#include "render/manifest.h"
#include "render/povray/povray_backend.h"
#include "render/render_runner.h"
#include "render/renderer.h"
#include "render_test_support.h"

using namespace flypath;
namespace fs = std::filesystem;

namespace {

RenderOptions chunkOptions(int chunkFrames) {
    RenderOptions options;
    options.progress = ProgressStyle::Quiet;
    options.jobs = 1;
    options.chunkFrames = chunkFrames;
    options.frameCheck = imageReadsBack;
    return options;
}

fs::path tinyScene() {
    return fs::path(FLYPATH_TEST_DATA_DIR) / "render" / "tiny.pov";
}

std::vector<FrameJob> tinyJobs(int count) {
    std::vector<FrameJob> jobs;
    for (const Pose& pose : test::tinyPoses(count))
        jobs.push_back({pose.frame, pose.time, frameSceneText(pose, "tiny.pov", 64, 48)});
    return jobs;
}

bool samePixels(const fs::path& a, const fs::path& b) {
    const OIIO::ImageBuf x(a.string());
    const OIIO::ImageBuf y(b.string());
    const auto comparison = OIIO::ImageBufAlgo::compare(x, y, 0.0f, 0.0f);
    return !comparison.error && comparison.maxerror == 0.0;
}

/// A chunk's frames of the tiny scene come fast: look often for the moment
/// between its second and its last frame (up to 10 s).
constexpr std::chrono::milliseconds kChunkPollStep{5};
constexpr int kChunkPollTries = 2000;

/// The pid of this process's child named `povray`, or -1.
pid_t childPovray() {
    for (const auto& entry : fs::directory_iterator("/proc")) {
        const std::string name = entry.path().filename().string();
        if (name.find_first_not_of("0123456789") != std::string::npos)
            continue;
        const std::optional<std::string> stat = tryReadWholeFile(entry.path() / "stat");
        if (!stat)
            continue;
        const size_t close = stat->rfind(')');
        const size_t open = stat->find('(');
        if (close == std::string::npos || open == std::string::npos)
            continue;
        const std::string comm = stat->substr(open + 1, close - open - 1);
        char state = 0;
        int parent = 0;
        if (std::sscanf(stat->c_str() + close + 2, "%c %d", &state, &parent) != 2)
            continue;
        if (comm == "povray" && parent == ::getpid())
            return static_cast<pid_t>(std::stol(name));
    }
    return -1;
}

}  // namespace

TEST_CASE("povray chunks are arithmetic progressions of frame times", "[render][chunk]") {
    FLYPATH_SKIP_WITHOUT_POVRAY();
    const PovrayBackend backend({tinyScene(), 64, 48}, chunkOptions(4));
    const FrameJob a{0, 0.0, ""};
    const FrameJob b{2, 0.5, ""};
    const FrameJob c{4, 1.0, ""};
    const FrameJob d{5, 1.25, ""};
    CHECK(backend.canExtendChunk({&a}, d));  // two frames set the step
    CHECK(backend.canExtendChunk({&a, &b}, c));
    CHECK_FALSE(backend.canExtendChunk({&a, &b, &c}, d));

    ChunkRequest request;
    request.outDir = test::freshOutputDir("chunk_launch");
    request.frames = {{10, 0.5, "pov/frame_0010.pov"},
                      {12, 0.75, "pov/frame_0012.pov"},
                      {14, 1.0, "pov/frame_0014.pov"}};
    const ChunkLaunch launch = backend.launch(request);
    const std::vector<std::string>& argv = launch.process.argv;
    const auto has = [&](const std::string& arg) {
        return std::find(argv.begin(), argv.end(), arg) != argv.end();
    };
    CHECK(has("+Ipov/chunk_0010-0014.pov"));
    CHECK(has("+KFI0"));
    CHECK(has("+KFF2"));
    CHECK(has("+KI0.5"));
    CHECK(has("+KF1"));
    CHECK(std::none_of(argv.begin(), argv.end(), [](const std::string& arg) {
        return arg.rfind("+K", 0) == 0 && arg.size() > 2 && (std::isdigit(arg[2]) || arg[2] == '-');
    }));
    REQUIRE(launch.images.size() == 3);
    CHECK(launch.images[2].filename().string() == "chunk_0010-0014.tmp-" +
                                                      std::to_string(::getpid()) + "-" +
                                                      processMachineId() + "_2.png");
    const std::string driver = readWholeFile(request.outDir / "pov" / "chunk_0010-0014.pov");
    CHECK_THAT(driver, Catch::Contains("#case (1) #include \"pov/frame_0012.pov\" #break"));
}

TEST_CASE("a failed frame in a chunk keeps the frames before it and renders those after it",
          "[render][chunk][povray]") {
    FLYPATH_SKIP_WITHOUT_POVRAY();
    const fs::path dir = test::freshOutputDir("chunk_failed_frame");
    std::vector<FrameJob> jobs = tinyJobs(6);
    jobs[3].sceneText += "this_is_not_sdl\n";  // a parse error in frame 3 only
    const RenderRunner runner = povrayRunner({tinyScene(), 64, 48}, chunkOptions(6));
    std::ostringstream out;
    std::ostringstream err;
    const RenderReport report = runner.run(jobs, dir, out, err);
    CHECK(report.summaryLine() == "rendered 5, skipped 0, failed 1");
    CHECK(report.frames[3].outcome == FrameOutcome::Failed);
    CHECK(report.frames[3].attempts == 1);  // the scene is at fault: not tried again
    REQUIRE_FALSE(report.frames[3].errorLines.empty());
    CHECK_THAT(report.frames[3].errorLines[0], Catch::Contains("this_is_not_sdl"));
    for (const int frame : {0, 1, 2, 4, 5})
        CHECK(report.frames[static_cast<size_t>(frame)].outcome == FrameOutcome::Rendered);
    // Frames 0-2 rendered in the chunk, whose log each frame's log is.
    CHECK(fs::equivalent(dir / "logs" / "frame_0000.log", dir / "logs" / "chunk_0000-0005.log"));
    // Frames 4 and 5 rendered alone after the chunk stopped at frame 3.
    CHECK_FALSE(
        fs::equivalent(dir / "logs" / "frame_0004.log", dir / "logs" / "chunk_0000-0005.log"));
    CHECK(RenderManifest::load(manifestFile(dir)).frames().size() == 5);
    CHECK(test::frameTemporaries(dir).empty());
}

TEST_CASE(
    "povray killed in the middle of a chunk: every frame ends whole and identical to "
    "one frame per process",
    "[render][chunk][povray]") {
    FLYPATH_SKIP_WITHOUT_POVRAY();
    const fs::path dir = test::freshOutputDir("chunk_killed");
    constexpr int kFrames = 12;
    const std::vector<FrameJob> jobs = tinyJobs(kFrames);

    // The reference: one frame per process.
    const RenderRunner single = povrayRunner({tinyScene(), 64, 48}, chunkOptions(1));
    std::ostringstream out;
    std::ostringstream err;
    REQUIRE(single.run(jobs, dir / "single", out, err).rendered == kFrames);

    // One process for all twelve, killed with SIGKILL once two frames are in place.
    const RenderRunner chunked = povrayRunner({tinyScene(), 64, 48}, chunkOptions(kFrames));
    const fs::path outDir = dir / "chunked";
    RenderReport report;
    std::thread renderer([&] { report = chunked.run(jobs, outDir, out, err); });
    pid_t killed = -1;
    test::pollUntil(
        [&] {
            std::error_code ec;
            if (fs::exists(outDir / "frames" / "frame_0001.png", ec) &&
                !fs::exists(outDir / "frames" / "frame_0011.png", ec)) {
                killed = childPovray();
                if (killed > 0)
                    ::kill(killed, SIGKILL);
            }
            return killed > 0;
        },
        kChunkPollStep, kChunkPollTries);
    renderer.join();
    REQUIRE(killed > 0);  // else the chunk ended before the kill: nothing was tested
    CHECK(report.summaryLine() == "rendered 12, skipped 0, failed 0");
    int retried = 0;
    for (const FrameResult& frame : report.frames) {
        if (frame.attempts == 2) {
            ++retried;
            CHECK_THAT(frame.firstAttemptFailure, Catch::Contains("killed by signal 9"));
        }
    }
    CHECK(retried == 1);  // the frame povray was at; the later ones ran as first attempts
    CHECK(report.frames[0].attempts == 1);
    CHECK(report.frames[1].attempts == 1);
    for (int frame = 0; frame < kFrames; ++frame) {
        const std::string name = frameStem(frame) + ".png";
        INFO(name);
        CHECK(imageReadsBack(outDir / "frames" / name, 64, 48));
        CHECK(samePixels(outDir / "frames" / name, dir / "single" / "frames" / name));
    }
    CHECK(RenderManifest::load(manifestFile(outDir)).frames().size() == kFrames);
    CHECK(test::frameTemporaries(outDir).empty());

    INFO("the hashes do not depend on the chunking: a rerun in chunks renders nothing");
    CHECK(chunked.run(jobs, dir / "single", out, err).summaryLine() ==
          "rendered 0, skipped 12, failed 0");
}

TEST_CASE("a first render is chunked by default: each process slot gets an equal share",
          "[render][chunk][povray]") {
    FLYPATH_SKIP_WITHOUT_POVRAY();
    const fs::path dir = test::freshOutputDir("chunk_first_render");
    RenderOptions options = chunkOptions(0);
    options.jobs = 2;
    const RenderRunner runner = povrayRunner({tinyScene(), 64, 48}, options);
    std::ostringstream out;
    std::ostringstream err;
    // No manifest, nothing measured: 5 frames over 2 slots, chunks of 3.
    const std::vector<FrameJob> jobs = tinyJobs(5);
    const RenderReport report = runner.run(jobs, dir, out, err);
    CHECK(report.summaryLine() == "rendered 5, skipped 0, failed 0");
    // Hashed after the frames started (povray's identity came meanwhile), as ever.
    for (size_t i = 0; i < jobs.size(); ++i)
        CHECK(report.frames[i].hash == runner.contentHash(jobs[i]));
    CHECK(fs::equivalent(dir / "logs" / "frame_0000.log", dir / "logs" / "chunk_0000-0002.log"));
    CHECK(fs::equivalent(dir / "logs" / "frame_0004.log", dir / "logs" / "chunk_0003-0004.log"));
    CHECK(RenderManifest::load(manifestFile(dir)).frames().size() == 5);
    CHECK(test::frameTemporaries(dir).empty());
}

TEST_CASE("the automatic chunk size fills every process slot and stops where start-up is cheap",
          "[render][chunk]") {
    const ProcessCosts povray{0.065, 0.3};
    INFO("nothing measured yet: as many as give each slot one chunk, at most 4");
    CHECK(automaticChunkFrames(25, 16, povray, 0.0) == 2);
    CHECK(automaticChunkFrames(64, 16, povray, 0.0) == 4);
    CHECK(automaticChunkFrames(100, 16, povray, 0.0) == kUnmeasuredChunkFrames);
    INFO("the end of a run: fewer frames unfinished than slots, one frame per process");
    CHECK(automaticChunkFrames(16, 16, povray, 0.0) == 1);
    CHECK(automaticChunkFrames(9, 16, povray, 0.06) == 1);
    INFO("cheap frames: as many as give each of the 16 slots one chunk");
    CHECK(automaticChunkFrames(25, 16, povray, 0.06) == 2);
    CHECK(automaticChunkFrames(16, 16, povray, 0.06) == 1);
    CHECK(automaticChunkFrames(1000, 16, povray, 0.06) == 22);  // ceil(0.065 / 0.003)
    CHECK(automaticChunkFrames(1000, 16, povray, 0.13) == 10);
    INFO("frames that cost 2 CPU-s: start-up is under 5 % already");
    CHECK(automaticChunkFrames(1000, 16, povray, 2.0) == 1);
    INFO("a backend that takes seconds to start chunks before anything is measured");
    CHECK(automaticChunkFrames(100, 8, {3.4, 3.4}, 0.0) == 13);
    CHECK(automaticChunkFrames(1, 8, {3.4, 3.4}, 0.0) == 1);
}

TEST_CASE("SIGTERM in the middle of a chunk keeps its finished frames, and the run resumes",
          "[render][chunk][povray]") {
    FLYPATH_SKIP_WITHOUT_POVRAY();
    const fs::path dir = test::freshOutputDir("chunk_interrupted");
    constexpr int kFrames = 12;
    const std::vector<FrameJob> jobs = tinyJobs(kFrames);
    const RenderRunner chunked = povrayRunner({tinyScene(), 64, 48}, chunkOptions(kFrames));
    std::ostringstream out;
    std::ostringstream err;
    RenderReport report;
    // The signal goes to this process, as a user's kill would (see
    // render_runner_test.cpp on why the render runs on a thread).
    std::thread renderer([&] { report = chunked.run(jobs, dir, out, err); });
    const bool sent = test::pollUntil(
        [&] {
            std::error_code ec;
            if (fs::exists(dir / "frames" / "frame_0001.png", ec) &&
                !fs::exists(dir / "frames" / "frame_0011.png", ec)) {
                ::kill(::getpid(), SIGTERM);
                return true;
            }
            return false;
        },
        kChunkPollStep, kChunkPollTries);
    renderer.join();
    REQUIRE(sent);
    CHECK(report.interrupted);
    const int kept = report.rendered;
    CHECK(kept >= 2);
    CHECK(kept < kFrames);
    for (int frame = 0; frame < kFrames; ++frame) {
        const bool done =
            report.frames[static_cast<size_t>(frame)].outcome == FrameOutcome::Rendered;
        CHECK(done == (frame < kept));  // a prefix of the chunk
        CHECK(fs::exists(dir / "frames" / (frameStem(frame) + ".png")) == done);
    }
    CHECK(RenderManifest::load(manifestFile(dir)).frames().size() == static_cast<size_t>(kept));
    CHECK(test::frameTemporaries(dir).empty());

    const RenderReport resumed = chunked.run(jobs, dir, out, err);
    CHECK(resumed.summaryLine() == "rendered " + std::to_string(kFrames - kept) + ", skipped " +
                                       std::to_string(kept) + ", failed 0");
}
