#pragma once
/// The renderer `flypath compare` uses for each mode: the render runner.

#include <optional>
#include "image_commands/compare_command.h"

#include "commands/render_command.h"
#include "render/render_runner.h"

namespace flypath {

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
