#pragma once
/// Frame jobs and povray command lines: from sampled poses to what the
/// runner renders, and the command it runs for each frame.

#include <filesystem>
#include <string>
#include <vector>

#include "path/camera_path.h"
#include "render/povray.h"
#include "render/render_options.h"

namespace flypath {

/// One frame to render: what the scene file holds and the clock it runs at.
struct FrameJob {
    int frame = 0;          ///< names the files; normally also `flypath_frame`
    double time = 0.0;      ///< passed as +K, POV-Ray's `clock`
    std::string sceneText;  ///< the complete frame scene (frameSceneText, or any SDL)
};

/// What every frame of one run shares.
struct RenderSetup {
    std::filesystem::path sceneFile;  ///< the path's scene; its folder is +L
    int width = 320;
    int height = 240;
};

/// Error(BadInput) unless the setup's scene is a file and its size positive.
void checkRenderSetup(const RenderSetup& setup);

/// The poses `options.frames` selects, in its order (every pose when empty); a frame
/// that is not one of the poses' is Error(BadInput).
std::vector<const Pose*> selectedPoses(const std::vector<Pose>& poses,
                                       const RenderOptions& options);

/// The jobs for sampled poses over `path`'s scene: frameSceneText per pose,
/// filtered by `options.frames` (each must be one of the poses' frames, else
/// Error(BadInput)), at the path's size unless `options` overrides it.
std::vector<FrameJob> frameJobs(const CameraPath& path, const std::vector<Pose>& poses,
                                const RenderOptions& options);

/// The setup for `path`: its scene (Error(BadInput) when it names none) and
/// size, overridden by `options`.
RenderSetup renderSetup(const CameraPath& path, const RenderOptions& options);

/// The folder of the setup's scene, absolute: POV-Ray's include folder (+L).
std::filesystem::path sceneFolder(const RenderSetup& setup);

/// The povray command for one frame as the runner runs it, with OUTDIR as the
/// working directory (used by `flypath emit` for render.sh): the scene and
/// image named relative to OUTDIR (render/output_layout.h).
PovrayFrameCommand frameCommand(const RenderSetup& setup, const RenderOptions& options,
                                const FrameJob& job);

}  // namespace flypath
