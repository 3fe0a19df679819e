#pragma once
/// The render.sh that `flypath emit` writes: the same frames `flypath render` would make, by
/// a POSIX sh script run elsewhere. The fixed text is scripts/povray_render.sh and
/// scripts/blender_render.sh (embedded at build time); flypath writes its values at the
/// line that begins `# @values`, each name quoted by core/quoting.h.

#include <string>
#include <string_view>
#include <vector>

#include "render/frame_jobs.h"
#include "render/render_options.h"

namespace flypath {

/// The text of render.sh for `jobs`: a POSIX sh script run from its folder
/// that takes a frame spec, skips frames already in frames/, runs povray
/// processes in parallel (xargs -P), writes each frame under a temporary name
/// renamed once povray exits 0, ends with `rendered N, skipped M, failed K`
/// and exits 3 when a frame failed. `library` is how povray finds the scene
/// (`+Lscene +Llibrary` in a bundle, else an INI file), plain words only.
std::string renderScript(const RenderSetup& setup, const RenderOptions& options,
                         const std::vector<FrameJob>& jobs, const std::string& povray,
                         const std::string& library);

/// render.sh for a Blender path: from its folder, runs `commandLine` (words already quoted
/// for sh) once, after making frames/.
std::string blenderRenderShell(const std::string& commandLine);

/// scripts/povray_render.sh and scripts/blender_render.sh, as embedded.
std::string_view povrayRenderShTemplate();
std::string_view blenderRenderShTemplate();

}  // namespace flypath
