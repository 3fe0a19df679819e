#pragma once
/// POV-Ray's frame jobs and command lines: from sampled poses to the scene
/// text the runner renders over the path's .pov scene, and the povray
/// command it runs for each frame.

#include <filesystem>
#include <vector>

#include "path/camera_path.h"
#include "render/frame_jobs.h"
#include "render/povray/povray.h"
#include "render/render_options.h"

namespace flypath {

/// The jobs for sampled poses over `path`'s scene: frameSceneText per pose,
/// filtered by `options.frames` (each must be one of the poses' frames, else
/// Error(BadInput)), at the path's size unless `options` overrides it.
std::vector<FrameJob> frameJobs(const CameraPath& path, const std::vector<Pose>& poses,
                                const RenderOptions& options);

/// frameJobs' job of one pose, as a FrameJobMaker (render/frame_jobs.h). Error(BadInput)
/// when `path` names no scene (renderSetup).
FrameJobMaker povrayJobMaker(const CameraPath& path, const RenderOptions& options);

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
