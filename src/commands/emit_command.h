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
    std::string frames;    ///< `--frames` spec; empty: all
    std::string size;      ///< `--size WxH`; empty: the path's
    RenderOptions render;  ///< quality and threads go into render.sh
    /// `--bundle`: copy the scene and every file it reaches into OUTDIR, so
    /// that OUTDIR renders anywhere povray is installed. Refused for a path
    /// rendered with Blender (Error(BadInput), exit 2, nothing written).
    bool bundle = false;
    std::optional<Renderer> renderer;  ///< `--renderer`, as for render
    BlenderRenderOptions blender;      ///< engine and samples go into render.sh
};

/// Where `--bundle` puts the scene's folder (the scene and the files it
/// reaches, by their names relative to it) and the files it reaches through
/// POV-Ray's library path, relative to OUTDIR.
inline constexpr const char* kBundleSceneDir = "scene";
inline constexpr const char* kBundleLibraryDir = "library";

/// Writes OUTDIR/pov/frame_NNNN.pov for each frame (removing other frames'
/// scenes an earlier emit left), the scene's copy with `bundle`, and an
/// executable OUTDIR/render.sh; prints what it wrote. For a path rendered with Blender:
/// OUTDIR/camera.py (`flypath export --format blender`), each frame's pose in OUTDIR/blender/,
/// the driver script and a render.sh running one Blender process over all the frames. Returns
/// 0; throws Error
/// on bad input (2) or I/O trouble (5).
int runEmit(const EmitCommandOptions& options, std::ostream& out, std::ostream& err);

}  // namespace flypath
