#pragma once
/// `flypath render PATH.yaml`: path file -> poses -> frames in OUTDIR.

#include <filesystem>
#include <iosfwd>
#include <optional>
#include <string>

#include "render/render_runner.h"
#include "rotation/orientation_track.h"

namespace flypath {

struct RenderCommandOptions {
    std::filesystem::path pathFile;
    std::filesystem::path outDir;                ///< empty: out/<path file's stem>
    std::optional<OrientationMode> orientation;  ///< overrides the path's mode
    std::string frames;                          ///< `--frames` spec; empty: all
    std::string size;                            ///< `--size WxH`; empty: the path's
    /// Progress style; unset: a bar when stdout is a terminal, else lines.
    std::optional<ProgressStyle> progress;
    bool assemble = true;  ///< run `flypath assemble` at the end (`--no-assemble`)
    RenderOptions render;  ///< jobs, threads, quality, force, fail-fast, timeout
};

/// OUTDIR for a path file when none is given: `out/<stem>`.
std::filesystem::path defaultOutDir(const std::filesystem::path& pathFile);

/// Runs the command. The last line on `out` is always `rendered N, skipped M,
/// failed K` once rendering has begun; failed frames are listed on `err`
/// before it. Returns 0, FramesFailed (3) or Interrupted (130); throws Error
/// for bad input (2), a missing povray (4) or I/O trouble (5).
int runRender(const RenderCommandOptions& options, std::ostream& out, std::ostream& err);

}  // namespace flypath
