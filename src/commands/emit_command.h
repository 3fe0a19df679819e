#pragma once
/// `flypath emit PATH.yaml -o OUTDIR`: the per-frame scenes and a render.sh
/// with one povray command per frame, for rendering elsewhere.

#include <filesystem>
#include <iosfwd>
#include <optional>
#include <string>

#include "commands/render_command.h"
#include "render/render_runner.h"
#include "rotation/orientation_track.h"

namespace flypath {

struct EmitCommandOptions {
    std::filesystem::path pathFile;
    std::filesystem::path outDir;  ///< empty: out/<path file's stem>
    std::optional<OrientationMode> orientation;
    std::string frames;                ///< `--frames` spec; empty: all
    std::string size;                  ///< `--size WxH`; empty: the path's
    RenderOptions render;              ///< quality and threads go into render.sh
    std::optional<Renderer> renderer;  ///< `--renderer`, as for render
    BlenderRenderOptions blender;      ///< engine and samples go into render.sh
};

/// The text of render.sh for `jobs` (one povray command per frame, run from
/// the script's folder; exits non-zero if any frame failed).
std::string renderScript(const RenderSetup& setup, const RenderOptions& options,
                         const std::vector<FrameJob>& jobs, const std::string& povray);

/// Writes OUTDIR/pov/frame_NNNN.pov for each frame and an executable
/// OUTDIR/render.sh; prints what it wrote. For a path rendered with Blender: OUTDIR/camera.py
/// (`flypath export --format blender`), each frame's pose in OUTDIR/blender/, the driver
/// script and a render.sh running one Blender process over all the frames. Returns 0; throws Error
/// on bad input (2) or I/O trouble (5).
int runEmit(const EmitCommandOptions& options, std::ostream& out, std::ostream& err);

}  // namespace flypath
