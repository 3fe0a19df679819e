#pragma once
/// How `flypath compare` renders each of its modes: the request and outcome
/// of one mode's render, the callback type compare receives (so that tests
/// pass a stand-in), and runnerRenderer, the render runner behind it.

#include <filesystem>
#include <functional>
#include <optional>
#include <ostream>
#include <vector>

#include "path/camera_path.h"
#include "render/output_layout.h"
#include "render/renderer.h"

namespace flypath {

/// One mode's render: every pose of `path` into `outDir` (the runner's layout,
/// frames in outDir/frames), taking identical frames from `reuseFrom` (the
/// earlier modes' folders) instead of rendering them again.
struct ModeRenderRequest {
    const CameraPath* path = nullptr;
    OrientationMode mode = OrientationMode::Squad;
    const std::vector<Pose>* poses = nullptr;
    std::filesystem::path outDir;
    std::vector<std::filesystem::path> reuseFrom;
    /// The frames to render, by Pose::frame, sorted; empty: every pose.
    std::vector<int> frames;
    /// How the frame files are named: as `render` names a path's frames
    /// (compareFrameNaming), which the side-by-side step reads.
    FrameNaming naming;
};

struct ModeRenderOutcome {
    int rendered = 0;
    int skipped = 0;  ///< unchanged since the last run (reused ones included)
    int reused = 0;   ///< taken from an earlier mode
    int failed = 0;
    bool interrupted = false;
};

/// What renders a mode; `flypath compare` passes the render runner
/// (runnerRenderer), tests pass a stand-in.
using ModeRenderer = std::function<ModeRenderOutcome(const ModeRenderRequest&, std::ostream& out,
                                                     std::ostream& err)>;

/// A ModeRenderer that renders each mode with renderPath into its folder,
/// passing the earlier modes' folders as RenderOptions::reuseFrom so that a
/// frame with the same content hash (same pose, same scene text) is linked,
/// not rendered again. `options` supplies jobs, size, quality, force and
/// progress (and the frame check: the runner's libpng check when it has none);
/// its frames and reuseFrom are the request's.
/// Each mode renders with the renderer chooseRenderer picks for the path and `renderer`
/// (Blender with `blender`'s program, engine and samples); the panels, heat maps, plots and
/// report do not depend on it.
ModeRenderer runnerRenderer(const RenderOptions& options,
                            const std::optional<Renderer>& renderer = std::nullopt,
                            const BlenderRenderOptions& blender = {});

}  // namespace flypath
