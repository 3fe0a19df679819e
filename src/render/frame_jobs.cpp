#include "render/frame_jobs.h"

#include <algorithm>
#include <map>
#include <system_error>

#include "core/error.h"
#include "core/input_file.h"
#include "core/parallel_tasks.h"
#include "core/usable_cpus.h"

namespace flypath {

namespace fs = std::filesystem;

std::vector<FrameJob> makeFrameJobs(const std::vector<const Pose*>& poses,
                                    const FrameJobMaker& make) {
    std::vector<FrameJob> jobs(poses.size());
    // On every usable core: a million frames' scene texts took 2.5 s on one (issue 22).
    constexpr std::size_t kFramesPerTask = 1024;
    const std::size_t tasks = (poses.size() + kFramesPerTask - 1) / kFramesPerTask;
    runTasks(tasks, usableCpuCount(), [&](std::size_t task) {
        const std::size_t end = std::min(poses.size(), (task + 1) * kFramesPerTask);
        for (std::size_t i = task * kFramesPerTask; i < end; ++i)
            make(*poses[i], jobs[i]);
    });
    return jobs;
}

void setJobTimes(FrameJob& job, const Pose& pose) {
    job.frame = pose.frame;
    job.time = pose.time;
    job.subframeTimes.clear();
    for (const Pose& sub : pose.subframes)
        job.subframeTimes.push_back(sub.time);
}

void checkRenderSetup(const RenderSetup& setup) {
    FileProblem problem;  // a FIFO or device, which POV-Ray would wait on, is refused too
    if (!openRegularFile(setup.sceneFile, problem).valid()) {
        throw Error(ExitCode::BadInput,
                    "scene file '" + setup.sceneFile.string() + "' " + problem.reason);
    }
    if (setup.width <= 0 || setup.height <= 0) {
        throw Error(ExitCode::BadInput, "image size must be positive");
    }
}

std::vector<const Pose*> selectedPoses(const std::vector<Pose>& poses,
                                       const RenderOptions& options) {
    std::vector<const Pose*> selected;
    if (options.frames.empty()) {
        for (const Pose& pose : poses)
            selected.push_back(&pose);
        return selected;
    }
    // Poses are numbered by their index (sampleTrack): a few frames of a long path
    // are found there, without a map of every pose (a million for 6 frames, issue 22).
    std::map<int, const Pose*> byFrame;
    for (const int frame : options.frames) {
        if (frame >= 0 && static_cast<std::size_t>(frame) < poses.size() &&
            poses[static_cast<std::size_t>(frame)].frame == frame) {
            selected.push_back(&poses[static_cast<std::size_t>(frame)]);
            continue;
        }
        if (byFrame.empty()) {
            for (const Pose& pose : poses)
                byFrame[pose.frame] = &pose;
        }
        const auto it = byFrame.find(frame);
        if (it == byFrame.end()) {
            throw Error(ExitCode::BadInput,
                        "frame " + std::to_string(frame) + " is not a frame of the path");
        }
        selected.push_back(it->second);
    }
    return selected;
}

}  // namespace flypath
