#include "render/povray/povray_jobs.h"

#include <algorithm>

#include "core/error.h"
#include "pov/scene_writer.h"
#include "render/output_layout.h"

namespace flypath {

namespace fs = std::filesystem;

fs::path sceneFolder(const RenderSetup& setup) {
    return fs::absolute(setup.sceneFile).lexically_normal().parent_path();
}

PovrayFrameCommand frameCommand(const RenderSetup& setup, const RenderOptions& options,
                                const FrameJob& job) {
    const OutputLayout relative({},
                                options.naming.value_or(FrameNaming{}));  // povray runs in OUTDIR
    PovrayFrameCommand command;
    command.sceneFile = relative.scene(job.frame);
    command.outputFile = relative.image(job.frame);
    command.includeDir = sceneFolder(setup);
    command.width = setup.width;
    command.height = setup.height;
    command.time = job.time;
    command.quality = options.quality;
    command.threads = std::max(1, options.threadsPerProcess);
    return command;
}

RenderSetup renderSetup(const CameraPath& path, const RenderOptions& options) {
    if (path.scene.empty()) {
        const std::string file = path.file.empty() ? "the path" : path.file.string();
        throw Error(ExitCode::BadInput,
                    file + " names no scene: add `scene: FILE.pov` to render it");
    }
    RenderSetup setup;
    setup.sceneFile = path.scene;
    setup.width = options.width.value_or(path.width);
    setup.height = options.height.value_or(path.height);
    return setup;
}

FrameJobMaker povrayJobMaker(const CameraPath& path, const RenderOptions& options) {
    const RenderSetup setup = renderSetup(path, options);
    return [include = setup.sceneFile.filename().string(), width = setup.width,
            height = setup.height](const Pose& pose, FrameJob& job) {
        setJobTimes(job, pose);
        job.sceneText.clear();
        appendFrameSceneText(job.sceneText, pose, include, width, height);
    };
}

std::vector<FrameJob> frameJobs(const CameraPath& path, const std::vector<Pose>& poses,
                                const RenderOptions& options) {
    const FrameJobMaker make = povrayJobMaker(path, options);
    return makeFrameJobs(selectedPoses(poses, options), make);
}

}  // namespace flypath
