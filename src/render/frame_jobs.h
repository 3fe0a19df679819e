#pragma once
/// What the runner renders, whatever the renderer: frame jobs, what every
/// frame of a run shares, and the selection of poses. POV-Ray's jobs and
/// command lines are render/povray/povray_jobs.h; Blender's,
/// render/blender/blender_backend.h.

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "path/camera_path.h"
#include "render/render_options.h"

namespace flypath {

/// One frame to render: what the scene file holds and the clock it runs at.
struct FrameJob {
    int frame = 0;          ///< names the files; normally also `flypath_frame`
    double time = 0.0;      ///< passed as +K, POV-Ray's `clock`
    std::string sceneText;  ///< the complete frame scene (frameSceneText, or any SDL)
    /// A motion-blurred frame's sub-frame times (Pose::subframes), in order: the frame is
    /// the average of one render at each (render_backend.h). Empty for a sharp frame.
    std::vector<double> subframeTimes{};
};

/// What every frame of one run shares.
struct RenderSetup {
    std::filesystem::path sceneFile;  ///< the path's scene; its folder is +L
    int width = 320;
    int height = 240;
};

/// Makes one pose's job over `job`, reusing its buffers (the capacity of its scene text and
/// sub-frame times): a caller that takes a frame at a time into one job allocates nothing a
/// frame (`flypath status` hashes a million). A renderer's is render/renderer.h's
/// rendererJobMaker.
using FrameJobMaker = std::function<void(const Pose& pose, FrameJob& job)>;

/// `make` of each pose, in order, on every usable core (a task's jobs written by one thread).
std::vector<FrameJob> makeFrameJobs(const std::vector<const Pose*>& poses,
                                    const FrameJobMaker& make);

/// `job`'s frame, time and sub-frame times (those of `pose.subframes`, in order) from `pose`:
/// what a job takes from its pose whatever the renderer.
void setJobTimes(FrameJob& job, const Pose& pose);

/// Error(BadInput) unless the setup's scene is a file and its size positive.
void checkRenderSetup(const RenderSetup& setup);

/// The poses `options.frames` selects, in its order (every pose when empty); a frame
/// that is not one of the poses' is Error(BadInput).
std::vector<const Pose*> selectedPoses(const std::vector<Pose>& poses,
                                       const RenderOptions& options);

}  // namespace flypath
