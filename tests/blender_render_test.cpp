// flypath render of a path whose scene is a .blend: Blender behind the render seam
// (render/blender/blender_backend.h), with the runner's promises: every frame, resume, and
// re-rendering only what a moved key changes. One Blender run per render, few frames.

#include <algorithm>
#include <chrono>
#include <fstream>
#include <sstream>
#include <string>

#include <catch2/catch.hpp>

#include "blender/camera_frames.h"
#include "blender/render_driver.h"
#include "blender_test_support.h"
#include "commands/render_command.h"
#include "core/atomic_file.h"
#include "path/path_file.h"
#include "path/sampling.h"
#include "render/blender/blender_backend.h"
#include "render/png_check.h"
#include "render_test_support.h"

using namespace flypath;
namespace fs = std::filesystem;

namespace {

// Three keys, linear and slerp, so that moving the last key changes only the second
// segment's frames (4 .. 8 of 9 at 4 fps).
std::string pathText(const fs::path& blend, double lastX) {
    return "fps: 4\nsize: [64, 48]\nscene: {blender: " + blend.string() +
           "}\ninterpolation: {orientation: slerp, position: linear}\nkeys:\n"
           "  - {time: 0, position: [0, 1.2, -8], look_at: [0, 1, 0]}\n"
           "  - {time: 1, position: [2, 1.5, -7], look_at: [0, 1, 0], fov: 50}\n"
           "  - {time: 2, position: [" +
           std::to_string(lastX) + ", 2, -5], look_at: [0, 1, 0], fov: 40}\n";
}

int render(const fs::path& pathFile, const fs::path& outDir, std::string& summary) {
    RenderCommandOptions options;
    options.pathFile = pathFile;
    options.outDir = outDir;
    options.assemble = false;
    options.progress = ProgressStyle::Quiet;
    std::ostringstream out, err;
    const int code = runRender(options, out, err);
    summary = out.str();
    INFO(err.str());
    return code;
}

}  // namespace

TEST_CASE("a .blend path renders with Blender, resumes, and re-renders only moved frames",
          "[blender][blender-run][render]") {
    FLYPATH_SKIP_WITHOUT_BLENDER();
    const fs::path dir = test::freshOutputDir("blender_render");
    const fs::path blend = test::markersBlend();
    const fs::path pathFile = dir / "markers.yaml";
    writeFileAtomically(pathFile, pathText(blend, 4));
    std::string summary;

    REQUIRE(render(pathFile, dir / "out", summary) == 0);
    CHECK(summary == "rendered 9, skipped 0, failed 0\n");
    for (int frame = 0; frame < 9; ++frame) {
        const fs::path image = OutputLayout(dir / "out").image(frame);
        INFO(image.string());
        CHECK(pngIsWhole(image, 64, 48));
    }

    REQUIRE(render(pathFile, dir / "out", summary) == 0);
    CHECK(summary == "rendered 0, skipped 9, failed 0\n");

    writeFileAtomically(pathFile, pathText(blend, 5));  // the last key moves
    REQUIRE(render(pathFile, dir / "out", summary) == 0);
    CHECK(summary == "rendered 4, skipped 5, failed 0\n");
}

TEST_CASE("the renderer follows the path's scenes and --renderer", "[blender]") {
    CameraPath both;
    both.scene = "/s/room.pov";
    both.blenderScene = "/s/room.blend";
    CHECK(chooseRenderer(both, std::nullopt) == Renderer::Povray);
    CHECK(chooseRenderer(both, Renderer::Blender) == Renderer::Blender);
    CameraPath blendOnly;
    blendOnly.blenderScene = "/s/room.blend";
    CHECK(chooseRenderer(blendOnly, std::nullopt) == Renderer::Blender);
    CHECK_THROWS_WITH(chooseRenderer(blendOnly, Renderer::Povray),
                      Catch::Contains("names only a Blender scene"));
    CameraPath povOnly;
    povOnly.scene = "/s/room.pov";
    CHECK_THROWS_WITH(chooseRenderer(povOnly, Renderer::Blender),
                      Catch::Contains("names no Blender scene"));
}

TEST_CASE("scene: takes a .blend, a .pov, or a map of both", "[blender][yaml]") {
    const fs::path dir = test::freshOutputDir("blender_scene_field");
    writeFileAtomically(dir / "a.blend", "x");
    writeFileAtomically(dir / "a.pov", "x");
    const std::string keys =
        "keys:\n  - {time: 0, position: [0, 0, 0], quaternion: [1, 0, 0, 0]}\n"
        "  - {time: 1, position: [1, 0, 0], quaternion: [1, 0, 0, 0]}\n";
    const PathLoadResult blend = parsePathText("scene: a.blend\n" + keys, dir / "p.yaml");
    REQUIRE_FALSE(hasErrors(blend.diagnostics));
    CHECK(blend.path.scene.empty());
    CHECK(blend.path.blenderScene == dir / "a.blend");
    const PathLoadResult map =
        parsePathText("scene: {povray: a.pov, blender: a.blend}\n" + keys, dir / "p.yaml");
    REQUIRE_FALSE(hasErrors(map.diagnostics));
    CHECK(map.path.scene == dir / "a.pov");
    CHECK(map.path.blenderScene == dir / "a.blend");
    const PathLoadResult typo =
        parsePathText("scene: {povray: a.pov, blendr: a.blend}\n" + keys, dir / "p.yaml");
    CHECK(hasErrors(typo.diagnostics));
}

TEST_CASE("a .blend's dependencies are the files its bytes name", "[blender]") {
    const fs::path dir = test::freshOutputDir("blender_dependencies");
    writeFileAtomically(dir / "wood.png", "pixels");
    writeFileAtomically(dir / "unused.png", "pixels");
    std::string bytes = "BLENDER-v304REND";
    bytes += std::string("\0\0//wood.png\0", 13);
    bytes += std::string("\0//missing.png\0", 15);
    bytes += std::string("\0") + (dir / "unused.png").string() + std::string("\0", 1);
    bytes += std::string("x//wood.png\0", 12);  // inside another string: not a path
    std::ofstream(dir / "scene.blend", std::ios::binary) << bytes;
    const std::vector<fs::path> files = blendDependencies(dir / "scene.blend");
    REQUIRE(files.size() == 3);
    CHECK(files[0] == dir / "scene.blend");
    CHECK(files[1] == dir / "wood.png");
    CHECK(files[2] == dir / "unused.png");
    // Compressed: only the file itself.
    std::ofstream(dir / "zstd.blend", std::ios::binary)
        << std::string("\x28\xb5\x2f\xfd", 4) + bytes;
    CHECK(blendDependencies(dir / "zstd.blend").size() == 1);
}

namespace {

void makeExecutable(const fs::path& program) {
    fs::permissions(program, fs::perms::owner_exec, fs::perm_options::add);
}

// A stand-in for Blender that prints a version line and counts its runs in runs.txt
// beside it (the backend runs Blender only for --version until a chunk launches).
fs::path fakeBlender(const fs::path& dir, const std::string& name = "blender") {
    const fs::path program = dir / name;
    writeFileAtomically(program, "#!/bin/sh\necho run >>'" + (dir / "runs.txt").string() +
                                     "'\necho 'Blender 9.9.9'\n");
    makeExecutable(program);
    return program;
}

int runs(const fs::path& dir) {
    const std::string text = tryReadWholeFile(dir / "runs.txt").value_or("");
    return static_cast<int>(std::count(text.begin(), text.end(), '\n'));
}

}  // namespace

TEST_CASE("a Blender frame's hash covers the engine, samples, size and the .blend's files",
          "[blender]") {
    const fs::path dir = test::freshOutputDir("blender_hash_inputs");
    writeFileAtomically(dir / "wood.png", "pixels");
    std::ofstream(dir / "scene.blend", std::ios::binary)
        << std::string("BLENDER-v304\0//wood.png\0", 24);
    const FrameJob job{0, 0.0, "POSE = (0, 0, 0, 1, 0, 0, 0, 50)\n"};
    BlenderRenderOptions workbench;
    workbench.program = fakeBlender(dir).string();
    BlenderRenderOptions cycles = workbench;
    cycles.engine = BlenderEngine::Cycles;
    BlenderRenderOptions moreSamples = cycles;
    moreSamples.samples = 64;
    BlenderRenderOptions workbenchSamples = workbench;
    workbenchSamples.samples = 64;  // Workbench ignores --samples: the same pixels
    const fs::path cache = dir / "identity.txt";
    const auto backend = [&](int width, const BlenderRenderOptions& options) {
        return BlenderBackend(dir / "scene.blend", width, 48, options, cache);
    };
    const BlenderBackend a = backend(64, workbench);
    CHECK(a.imageOptions(job) != backend(64, cycles).imageOptions(job));
    CHECK(backend(64, cycles).imageOptions(job) != backend(64, moreSamples).imageOptions(job));
    CHECK(a.imageOptions(job) == backend(64, workbenchSamples).imageOptions(job));
    CHECK(a.imageOptions(job) != backend(80, workbench).imageOptions(job));
    CHECK(a.invariantHash() == backend(64, workbench).invariantHash());
    writeFileAtomically(dir / "wood.png", "other pixels");  // a file the .blend names
    CHECK(a.invariantHash() != backend(64, workbench).invariantHash());
}

TEST_CASE("Blender's identity is its version line and content, cached by path, size and mtime",
          "[blender]") {
    const fs::path dir = test::freshOutputDir("blender_identity");
    const fs::path blender = fakeBlender(dir);
    const fs::path cache = dir / "out" / "blender" / "identity.txt";
    const std::string identity = blenderIdentity(blender, cache);
    CHECK_THAT(identity, Catch::StartsWith("Blender 9.9.9\ncontent "));
    CHECK(runs(dir) == 1);
    CHECK(blenderIdentity(blender, cache) == identity);
    CHECK(runs(dir) == 1);  // cached: Blender's --version costs 1.3-2.4 s

    // The same program at another path, another mtime: asked again, the same identity.
    fs::create_directories(dir / "elsewhere");
    const fs::path copy = dir / "elsewhere" / "blender-copy";
    fs::copy_file(blender, copy);
    fs::last_write_time(copy, fs::last_write_time(blender) - std::chrono::hours(24 * 365));
    CHECK(blenderIdentity(copy, cache) == identity);
    CHECK(runs(dir) == 2);
    CHECK(blenderIdentity(copy, cache) == identity);
    CHECK(runs(dir) == 2);

    // Other bytes (another build of the same version) are another Blender.
    writeFileAtomically(copy, readWholeFile(blender) + "# rebuilt\n");
    makeExecutable(copy);
    const std::string rebuilt = blenderIdentity(copy, cache);
    CHECK_THAT(rebuilt, Catch::StartsWith("Blender 9.9.9\ncontent "));
    CHECK(rebuilt != identity);
    CHECK(runs(dir) == 3);
}

TEST_CASE("Blender gets --threads as -t before its other options", "[blender]") {
    const fs::path dir = test::freshOutputDir("blender_threads_argv");
    std::ofstream(dir / "scene.blend", std::ios::binary) << "BLENDER-v304";
    BlenderRenderOptions options;
    options.program = fakeBlender(dir).string();
    const BlenderBackend backend(dir / "scene.blend", 64, 48, options, dir / "identity.txt");
    ChunkRequest chunk;
    chunk.outDir = dir / "out";
    chunk.frames = {{0, 0.0, "blender/frame_0000.py"}, {1, 0.5, "blender/frame_0001.py"}};
    OutputLayout(chunk.outDir).create();
    fs::create_directories(OutputLayout(chunk.outDir).blenderDir());
    for (const int threads : {1, 3}) {
        chunk.threads = threads;
        const std::vector<std::string> argv = backend.launch(chunk).process.argv;
        const auto t = std::find(argv.begin(), argv.end(), "-t");
        const auto separator = std::find(argv.begin(), argv.end(), "--");
        REQUIRE(t != argv.end());
        REQUIRE(t + 1 != argv.end());
        CHECK(*(t + 1) == std::to_string(threads));
        CHECK(t < separator);  // Blender ignores its own options after `--`
    }
}

namespace {

// A constant yaw at 24 fps with `shutterLines` (tests/motion_blur_test.cpp's streak path).
CameraPath yawPath(const std::string& shutterLines) {
    return loadPathFileOrThrow([&] {
        const fs::path dir = test::freshOutputDir("blender_blur_path");
        const fs::path file = dir / "yaw.yaml";
        writeFileAtomically(file,
                            "fps: 24\nsize: [64, 48]\nscene: scene.blend\n"
                            "interpolation: {orientation: slerp, position: linear}\n" +
                                shutterLines +
                                "keys:\n"
                                "  - {time: 0, position: [0, 0, 0], axis_angle: {axis: [0, 1, 0], "
                                "degrees: -60}}\n"
                                "  - {time: 1, position: [1, 0, 0], axis_angle: {axis: [0, 1, 0], "
                                "degrees: 60}}\n");
        return file;
    }());
}

FrameJob blenderJob(const CameraPath& path, int frame) {
    RenderOptions options;
    options.frames = {frame};
    return blenderFrameJobs(path, sampleTrack(path, path.orientation), options).front();
}

}  // namespace

TEST_CASE("a blurred frame keys Blender's camera at its sub-frame times", "[blender-blur]") {
    const CameraPath path = yawPath("shutter: 0.5\nmotion_samples: 4\n");
    const std::vector<Pose> poses = sampleTrack(path, path.orientation);
    const Pose& pose = poses[12];
    REQUIRE(pose.subframes.size() == 4);
    const blender::BlenderPose b = blender::toBlenderPose(pose, path.fps, path.shutter);
    REQUIRE(b.blur);
    CHECK(b.blur->shutter == 0.5);  // Blender's shutter is in frames, flypath's a fraction
    REQUIRE(b.blur->keys.size() == 4);
    for (size_t i = 0; i < 4; ++i) {
        const blender::BlenderSubframe& key = b.blur->keys[i];
        const blender::BlenderPose sharp = blender::toBlenderPose(pose.subframes[i]);
        CHECK(key.offset == Approx(0.5 * ((static_cast<double>(i) + 0.5) / 4 - 0.5)).margin(1e-12));
        CHECK(key.location == sharp.location);
        CHECK(std::abs(dot(key.rotation, sharp.rotation)) == Approx(1.0).epsilon(1e-14));
        CHECK(dot(key.rotation, i ? b.blur->keys[i - 1].rotation : b.rotation) > 0.0);
        CHECK(key.lens == sharp.lens);
    }
    // Without the path's fps: the frame's camera alone (export's camera a frame).
    CHECK_FALSE(blender::toBlenderPose(pose).blur);

    // The pose file: the sharp POSE line, then the shutter and the keys.
    const FrameJob job = blenderJob(path, 12);
    CHECK(job.subframeTimes.size() == 4);
    Pose sharp = pose;
    sharp.subframes.clear();
    CHECK(job.sceneText.rfind(blender::blenderFrameText(sharp), 0) == 0);
    CHECK_THAT(job.sceneText, Catch::Contains("\nSHUTTER = 0.5\nSUBFRAMES = ((-0.1875, "));
}

TEST_CASE("shutter 0 gives Blender the pose files and hashes of a file without it",
          "[blender-blur]") {
    const FrameJob none = blenderJob(yawPath(""), 12);
    const FrameJob zero = blenderJob(yawPath("shutter: 0\n"), 12);
    CHECK(zero.sceneText == none.sceneText);
    CHECK(zero.subframeTimes.empty());
    CHECK(none.sceneText.find("SUBFRAMES") == std::string::npos);
}

TEST_CASE(
    "a blurred Blender frame's hash covers its shutter and sub-frames, and Workbench "
    "renders its sub-frames for the runner to average",
    "[blender-blur]") {
    const fs::path dir = test::freshOutputDir("blender_blur_backend");
    std::ofstream(dir / "scene.blend", std::ios::binary) << "BLENDER-v304";
    BlenderRenderOptions workbench;
    workbench.program = fakeBlender(dir).string();
    BlenderRenderOptions cycles = workbench;
    cycles.engine = BlenderEngine::Cycles;
    const BlenderBackend wb(dir / "scene.blend", 64, 48, workbench, dir / "identity.txt");
    const BlenderBackend cy(dir / "scene.blend", 64, 48, cycles, dir / "identity.txt");
    const FrameJob sharp = blenderJob(yawPath(""), 12);
    const FrameJob half = blenderJob(yawPath("shutter: 0.5\nmotion_samples: 4\n"), 12);
    const FrameJob whole = blenderJob(yawPath("shutter: 1\nmotion_samples: 4\n"), 12);
    const FrameJob more = blenderJob(yawPath("shutter: 0.5\nmotion_samples: 8\n"), 12);
    for (const BlenderBackend* backend : {&wb, &cy}) {
        CHECK(backend->imageOptions(half) != backend->imageOptions(sharp));
        CHECK(backend->imageOptions(half) != backend->imageOptions(whole));
        CHECK(backend->imageOptions(half) != backend->imageOptions(more));
    }
    CHECK(half.sceneText != whole.sceneText);
    CHECK(half.sceneText != more.sceneText);

    ChunkRequest chunk;
    chunk.outDir = dir / "out";
    chunk.frames = {{12, half.time, "blender/frame_0012.py", half.subframeTimes},
                    {13, half.time + 1 / 24.0, "blender/frame_0013.py", half.subframeTimes}};
    OutputLayout(chunk.outDir).create();
    fs::create_directories(OutputLayout(chunk.outDir).blenderDir());
    const ChunkLaunch accumulated = wb.launch(chunk);
    REQUIRE(accumulated.subframeImages.size() == 2);
    const std::string list = readWholeFile(OutputLayout(chunk.outDir).blenderChunk(12, 13));
    for (const std::vector<fs::path>& frame : accumulated.subframeImages) {
        CHECK(frame.size() == 4);
        for (const fs::path& sub : frame) {
            CHECK(sub.parent_path() == OutputLayout(chunk.outDir).framesDir());
            CHECK_THAT(list, Catch::Contains("\t" + sub.string()));
        }
    }
    CHECK(accumulated.subframeImages[0][3] != accumulated.subframeImages[1][0]);
    CHECK(cy.launch(chunk).subframeImages.empty());  // Cycles blurs in the engine
}
