#pragma once
/// The render.sh that `flypath emit` writes: the same frames `flypath render` would make, by
/// a POSIX sh script run elsewhere. The fixed text is scripts/povray_render.sh and
/// scripts/blender_render.sh (embedded at build time); flypath writes its values at the
/// line that begins `# @values`, each name quoted by core/quoting.h. farm slurm's
/// submit.sh and resubmit.sh are templates of the same kind.

#include <string>
#include <string_view>
#include <utility>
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
/// for sh) once, after making frames/. `averages` (a motion-blurred Workbench frame's
/// name without extension and sub-frame count): each frame's sub-frames,
/// frames/NAME.sub-J.png, averaged in linear light by oiiotool into frames/NAME.png
/// and removed; the script then exits 1 when Blender or an average failed.
std::string blenderRenderShell(const std::string& commandLine,
                               const std::vector<std::pair<std::string, int>>& averages = {});

/// `script` (one of the templates below) with its line that begins `# @values` replaced
/// by `values` (lines, each ending in a newline).
std::string filledScript(std::string_view script, const std::string& values);

/// scripts/povray_render.sh and scripts/blender_render.sh, as embedded.
std::string_view povrayRenderShTemplate();
std::string_view blenderRenderShTemplate();
/// scripts/farm_submit.sh and scripts/farm_resubmit.sh, as embedded: farm slurm's
/// submit.sh and resubmit.sh (commands/farm_command.cpp writes their values).
std::string_view farmSubmitShTemplate();
std::string_view farmResubmitShTemplate();

}  // namespace flypath
