// A frame's content hash, however its job is made (issue 22): `flypath status` makes each
// frame's job into one reused FrameJob (rendererJobMaker) and hashes the image options
// without a list of them; the hash must stay byte for byte what today's frameJobs and
// RenderRunner::contentHash give, or every OUTDIR rendered before an upgrade turns stale.
// The scene texts and option lists below were pinned from main at 20a88f9, before the
// change, for sharp, lens, motion-blurred and blurred-with-a-lens frames.
#include <catch2/catch.hpp>

#include <fstream>
#include <string>
#include <vector>

#include "blender/render_driver.h"
#include "core/atomic_file.h"
#include "fake_povray_support.h"
#include "pov/scene_writer.h"
#include "render/content_hash.h"
#include "render/renderer.h"
#include "render_test_support.h"

using namespace flypath;
namespace fs = std::filesystem;

namespace {

/// tinyPoses' pose at `frame`, its fov 55 + frame.
Pose basePose(int frame) {
    Pose pose = test::tinyPoses(frame + 1).back();
    pose.fov = 55.0 + frame;
    return pose;
}

enum class Kind { Sharp, Lens, Blurred, BlurredLens };

/// A pose of `kind` at `frame`: a lens focused at 4.5 + frame / 4, four sub-frames a
/// quarter of a frame apart whose position and fov move.
Pose poseOfKind(int frame, Kind kind) {
    Pose pose = basePose(frame);
    if (kind == Kind::Lens || kind == Kind::BlurredLens) {
        PoseLens lens;
        lens.focusDistance = 4.5 + 0.25 * frame;
        lens.fStop = 2.8;
        lens.aperture = 0.0625 + 0.001 * frame;
        lens.samples = 100;
        pose.lens = lens;
    }
    if (kind == Kind::Blurred || kind == Kind::BlurredLens) {
        for (int k = 0; k < 4; ++k) {
            Pose sub = basePose(frame);
            sub.time = pose.time + (k - 1.5) / 96.0;
            sub.position.x += 0.01 * k;
            sub.fov += 0.125 * k;
            sub.lens = pose.lens;
            pose.subframes.push_back(sub);
        }
    }
    return pose;
}

/// Frames 10-13 of each kind in turn, then again in another order and at other
/// frames: a reused job goes from long blurred texts to short sharp ones and back.
std::vector<Pose> posesOfEveryKind() {
    const Kind kinds[] = {Kind::Sharp, Kind::Lens,        Kind::Blurred, Kind::BlurredLens,
                          Kind::Sharp, Kind::BlurredLens, Kind::Lens,    Kind::Blurred};
    std::vector<Pose> poses;
    for (int i = 0; i < 8; ++i)
        poses.push_back(poseOfKind(10 + i, kinds[i]));
    return poses;
}

std::string fnv(const std::string& text) {
    ContentHash hash;
    hash.addBytes(text);
    return hash.hex();
}

/// The job as frameJobs made it before issue 22's change: a fresh scene text a frame.
FrameJob todaysPovrayJob(const Pose& pose) {
    std::vector<double> times;
    for (const Pose& sub : pose.subframes)
        times.push_back(sub.time);
    return {pose.frame, pose.time, frameSceneText(pose, "tiny.pov", 64, 48), times};
}

/// RenderRunner::contentHash as it was: the invariant, the scene text, then each image option.
std::string todaysHash(const RenderBackend& backend, const FrameJob& job) {
    ContentHash hash;
    hash.addField(backend.invariantHash());
    hash.addField(job.sceneText);
    for (const std::string& option : backend.imageOptions(job))
        hash.addField(option);
    return hash.hex();
}

const std::vector<std::string> kBlurOptions = {"motion-blur 4", "0.484375", "0.49479166666666663",
                                               "0.50520833333333337", "0.515625"};

std::vector<std::string> withBlur(std::vector<std::string> options) {
    options.insert(options.end(), kBlurOptions.begin(), kBlurOptions.end());
    return options;
}

/// A sharp job at frame 10 and a blurred one at frame 12, whose option lists are pinned.
const FrameJob kSharpJob{10, 10 / 24.0, "x", {}};
const FrameJob kBlurredJob{
    12, 0.5, "x", {0.484375, 0.49479166666666663, 0.50520833333333337, 0.515625}};

/// Every pose's job made into one reused FrameJob is frameJobs' job and today's, and
/// hashes as today's does.
void checkJobsAndHashes(const RenderRunner& runner, const FrameJobMaker& make,
                        const std::vector<FrameJob>& jobs, const std::vector<Pose>& poses,
                        const std::function<FrameJob(const Pose&)>& todaysJob) {
    REQUIRE(jobs.size() == poses.size());
    FrameJob reused;
    for (std::size_t i = 0; i < poses.size(); ++i) {
        INFO("frame " << poses[i].frame);
        make(poses[i], reused);
        const FrameJob today = todaysJob(poses[i]);
        for (const FrameJob* job : {static_cast<const FrameJob*>(&reused), &jobs[i]}) {
            CHECK(job->frame == today.frame);
            CHECK(job->time == today.time);
            CHECK(job->sceneText == today.sceneText);
            CHECK(job->subframeTimes == today.subframeTimes);
        }
        CHECK(runner.contentHash(reused) == todaysHash(runner.backend(), today));
        CHECK(runner.contentHash(jobs[i]) == todaysHash(runner.backend(), today));
    }
}

}  // namespace

TEST_CASE("POV-Ray scene texts of sharp, lens and blurred frames are those of 20a88f9",
          "[render][hash]") {
    // The FNV-1a of each text as main wrote it before issue 22's change (541, 622, 2006
    // and 2301 bytes).
    CHECK(fnv(frameSceneText(poseOfKind(10, Kind::Sharp), "tiny.pov", 64, 48)) ==
          "5c13cede4cc4f903");
    CHECK(fnv(frameSceneText(poseOfKind(11, Kind::Lens), "tiny.pov", 64, 48)) ==
          "3653ff98e72ee9ab");
    CHECK(fnv(frameSceneText(poseOfKind(12, Kind::Blurred), "tiny.pov", 64, 48)) ==
          "3975bfc85d41d5a5");
    CHECK(fnv(frameSceneText(poseOfKind(13, Kind::BlurredLens), "tiny.pov", 64, 48)) ==
          "a8161ddf69449323");
    std::string appended = "kept";
    appendFrameSceneText(appended, poseOfKind(13, Kind::BlurredLens), "tiny.pov", 64, 48);
    CHECK(appended ==
          "kept" + frameSceneText(poseOfKind(13, Kind::BlurredLens), "tiny.pov", 64, 48));
}

TEST_CASE("Blender pose texts of sharp, lens and blurred frames are those of 20a88f9",
          "[render][hash][blender]") {
    ShutterSettings shutter;
    shutter.open = 0.5;
    shutter.samples = 4;
    using blender::blenderFrameText;
    CHECK(fnv(blenderFrameText(poseOfKind(10, Kind::Sharp), 24.0)) == "a93b4434e3d4c70b");
    CHECK(fnv(blenderFrameText(poseOfKind(11, Kind::Lens), 24.0)) == "69f6ba23cdef3117");
    CHECK(fnv(blenderFrameText(poseOfKind(12, Kind::Blurred), 24.0, shutter)) ==
          "4f19a4f92971ace5");
    CHECK(fnv(blenderFrameText(poseOfKind(13, Kind::BlurredLens), 24.0, shutter)) ==
          "624f5c1d6722d4f4");
}

TEST_CASE("status's reused POV-Ray jobs hash as today's frameJobs and contentHash",
          "[render][hash]") {
    const fs::path dir = test::freshOutputDir("frame_hash/povray");
    test::copyRenderData("tiny_parts.inc", dir);
    CameraPath path = test::tinyPath(test::copyRenderData("tiny.pov", dir));
    const std::vector<Pose> poses = posesOfEveryKind();
    for (const RenderQuality quality : {RenderQuality::Preview, RenderQuality::Final}) {
        RenderOptions options = test::quietOptions();
        options.povray = test::fakePovrayProgram().string();
        options.quality = quality;
        const RenderRunner runner = makeRunner({Renderer::Povray}, path, options, dir / "out");
        checkJobsAndHashes(runner, rendererJobMaker(Renderer::Povray, path, options),
                           rendererFrameJobs(Renderer::Povray, path, poses, options), poses,
                           todaysPovrayJob);
        const std::vector<std::string> sharp =
            quality == RenderQuality::Final
                ? std::vector<std::string>{"+FN",  "+W64", "+H48", "+A0.3",
                                           "+AM2", "+R3",  "-J",   "+K0.41666666666666669"}
                : std::vector<std::string>{"+FN", "+W64", "+H48", "-A", "+K0.41666666666666669"};
        std::vector<std::string> blurred(sharp.begin(), sharp.end() - 1);
        blurred.push_back("+K0.5");
        CHECK(runner.backend().imageOptions(kSharpJob) == sharp);
        CHECK(runner.backend().imageOptions(kBlurredJob) == withBlur(blurred));
    }
}

TEST_CASE("status's reused Blender jobs hash as today's blenderFrameJobs and contentHash",
          "[render][hash][blender]") {
    const fs::path dir = test::freshOutputDir("frame_hash/blender");
    const fs::path blender = dir / "blender";  // a stand-in: the backend asks only --version
    writeFileAtomically(blender, "#!/bin/sh\necho 'Blender 9.9.9'\n");
    fs::permissions(blender, fs::perms::owner_exec, fs::perm_options::add);
    std::ofstream(dir / "scene.blend", std::ios::binary) << std::string("BLENDER-v304\0", 13);
    CameraPath path = test::tinyPath({});
    path.blenderScene = dir / "scene.blend";
    path.shutter.open = 0.5;
    path.shutter.samples = 4;
    const std::vector<Pose> poses = posesOfEveryKind();
    const auto todaysJob = [&path](const Pose& pose) {
        std::vector<double> times;
        for (const Pose& sub : pose.subframes)
            times.push_back(sub.time);
        return FrameJob{pose.frame, pose.time,
                        blender::blenderFrameText(pose, path.fps, path.shutter), times};
    };
    for (const BlenderEngine engine : {BlenderEngine::Workbench, BlenderEngine::Eevee}) {
        BlenderRenderOptions blenderOptions;
        blenderOptions.program = blender.string();
        blenderOptions.engine = engine;
        blenderOptions.samples = 16;
        const RenderOptions options = test::quietOptions();
        const RenderRunner runner =
            makeRunner({Renderer::Blender, blenderOptions}, path, options, dir / "out");
        checkJobsAndHashes(runner, rendererJobMaker(Renderer::Blender, path, options),
                           rendererFrameJobs(Renderer::Blender, path, poses, options), poses,
                           todaysJob);
        const std::vector<std::string> sharp =
            engine == BlenderEngine::Workbench
                ? std::vector<std::string>{"engine=workbench", "size=64x48"}
                : std::vector<std::string>{"engine=eevee", "size=64x48", "samples=16"};
        CHECK(runner.backend().imageOptions(kSharpJob) == sharp);
        CHECK(runner.backend().imageOptions(kBlurredJob) == withBlur(sharp));
    }
}
