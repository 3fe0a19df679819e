#pragma once
/// The one place that picks the renderer of a path and makes its backend
/// (render/render_backend.h): POV-Ray over the path's .pov scene
/// (render/povray/povray_backend.h) or Blender over its .blend
/// (render/blender/blender_backend.h). Every command that renders or hashes frames
/// (render, compare, status) goes through here.

#include <filesystem>
#include <iosfwd>
#include <memory>
#include <optional>
#include <vector>

#include "core/enum_names.h"
#include "path/camera_path.h"
#include "render/blender/blender_backend.h"
#include "render/povray/povray_jobs.h"
#include "render/render_runner.h"

namespace flypath {

/// Which renderer draws a path: POV-Ray over `scene` or Blender over `blenderScene`.
enum class Renderer { Povray, Blender };
/// "povray", "blender".
const EnumNames<Renderer>& rendererNames();

/// `--renderer` when given (the path must name that renderer's scene, else
/// Error(BadInput)); otherwise POV-Ray when the path names a .pov scene, else Blender when
/// it names a .blend, else POV-Ray (whose setup then says the path names no scene).
Renderer chooseRenderer(const CameraPath& path, const std::optional<Renderer>& requested);

/// A renderer and what it needs beyond RenderOptions.
struct RendererChoice {
    Renderer renderer;
    BlenderRenderOptions blender = {};  ///< Blender's program, engine and samples
};

/// The backend for `choice` over `setup` (its scene and size). POV-Ray:
/// checks the setup (Error(BadInput)) before it finds povray
/// (Error(ToolMissing)); Blender: finds Blender first, and caches its
/// identity in `outDir` (OutputLayout::blenderIdentityCache).
std::shared_ptr<const RenderBackend> makeBackend(const RendererChoice& choice,
                                                 const RenderSetup& setup,
                                                 const RenderOptions& options,
                                                 const std::filesystem::path& outDir);

/// The scene and size `choice` renders `path` with, `options` overriding
/// the size (POV-Ray: Error(BadInput) when the path names no scene).
RenderSetup rendererSetup(Renderer renderer, const CameraPath& path, const RenderOptions& options);

/// The runner for `path` with `choice`'s backend: what renderPath renders
/// with and what `flypath status` hashes frames with. A Blender run with
/// -j 0 gets one process per core.
RenderRunner makeRunner(const RendererChoice& choice, const CameraPath& path, RenderOptions options,
                        const std::filesystem::path& outDir);

/// The runner over POV-Ray for jobs of the caller's own (golden tests,
/// arbitrary scene text): `setup` checked first, as makeBackend does.
RenderRunner povrayRunner(const RenderSetup& setup, const RenderOptions& options);

/// The jobs `renderer` renders for `poses` of `path` (frameJobs or
/// blenderFrameJobs), filtered by `options.frames`.
std::vector<FrameJob> rendererFrameJobs(Renderer renderer, const CameraPath& path,
                                        const std::vector<Pose>& poses,
                                        const RenderOptions& options);

/// How `renderer` makes one pose's job of `path` (povrayJobMaker or blenderJobMaker): what
/// rendererFrameJobs does for each pose, a frame at a time into a reused job.
FrameJobMaker rendererJobMaker(Renderer renderer, const CameraPath& path,
                               const RenderOptions& options);

/// makeRunner + RenderRunner::run: renders `poses` of `path` into `outDir`
/// with the renderer `choice` names.
RenderReport renderPath(const RendererChoice& choice, const CameraPath& path,
                        const std::vector<Pose>& poses, const std::filesystem::path& outDir,
                        const RenderOptions& options, std::ostream& out, std::ostream& err);

}  // namespace flypath
