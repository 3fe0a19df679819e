#pragma once
/// What a caller chooses about a render: processes, threads, quality, size,
/// frames, reuse, progress, and how frames are checked.

#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "render/frame_check.h"
#include "render/output_layout.h"
#include "render/povray/povray.h"

namespace flypath {

class RenderManifest;

/// How progress is shown. The command picks Bar on a terminal, else Lines.
enum class ProgressStyle {
    Bar,    ///< one redrawn line: frames done/total, frames per second, ETA
    Lines,  ///< one line per frame rendered, reused or failed
    Quiet,  ///< nothing but failures (on the error stream)
};

/// Measured defaults (docs/rendering.md, options; bench/render_throughput.sh
/// --splits): POV-Ray's front end sleeps while it polls its back end, so one
/// povray process keeps a core idle much of the time. On 2 cores, 25 frames at
/// 320x240: 2 processes x 1 thread took 11.2 s, 1 x 2 took 20.7 s, 4 x 1
/// 6.2 s, 8 x 1 3.8 s, 12 x 1 3.8 s (under load). On the quiet machine,
/// `flypath render -j N --force`: 320x240 8 x 1 4.5-4.8 s, 12 x 1 4.0-4.2 s,
/// 16 x 1 3.9-4.0 s, 24 x 1 4.0 s; 640x480 8 x 1 10.8 s, 16 x 1 9.9 s. Hence
/// one thread per process and eight processes per core.
inline constexpr int kDefaultThreadsPerProcess = 1;
inline constexpr int kDefaultProcessesPerCore = 8;

struct RenderOptions {
    /// povray processes rendering at once; 0: kDefaultProcessesPerCore per
    /// core. One that has written its image and only shuts down (POV-Ray 3.7
    /// takes ~0.3 s) does not count, up to 2 * jobs processes alive.
    int jobs = 0;
    int threadsPerProcess = kDefaultThreadsPerProcess;  ///< povray +WT
    /// Frames one process renders in a run (`--chunk-frames`); 0: chosen by
    /// the runner (render/chunk_size.h); 1: one process per frame.
    int chunkFrames = 0;
    RenderQuality quality = RenderQuality::Preview;
    /// `--dof-samples`: overrides the path's `dof_samples` (path/lens.h) before sampling.
    std::optional<int> dofSamples;
    /// Overrides the path's width and height (`--size WxH`).
    std::optional<int> width;
    std::optional<int> height;
    bool force = false;     ///< render every selected frame, hashes or not
    bool failFast = false;  ///< start no new frame after the first failure
    /// Render every frame even when the first ones all fail with the same
    /// scene error (`--keep-going`; render/failure_policy.h stops such runs).
    bool keepGoing = false;
    double frameTimeoutSeconds = 600.0;  ///< per attempt; 0 = no limit
    /// Frames to render, by Pose::frame (renderPath); empty: every pose given.
    std::vector<int> frames;
    /// How frame files are named; unset: 4 digits from 0. `render` and `emit`
    /// set FrameNaming::forFrames of the path (prepareFrames), `compare` the
    /// same rule for each mode's folder (compareFrameNaming).
    std::optional<FrameNaming> naming;
    /// Other OUTDIRs to take identical frames from (same content hash).
    std::vector<std::filesystem::path> reuseFrom;
    ProgressStyle progress = ProgressStyle::Lines;
    /// Record finished frames in this run's own manifest fragment
    /// (OUTDIR/manifest.d) instead of manifest.json under a flock: for
    /// shared filesystems whose locks are local to each node (render/manifest.h).
    bool lockFreeManifest = false;
    /// The OUTDIR's manifest as `render` just read it under the folder's lock
    /// (render/output_folder.h's FolderClaim::manifest): the runner plans from it
    /// rather than read it again. Null: the runner reads it.
    std::shared_ptr<const RenderManifest> claimedManifest;
    std::string povray = "povray";  ///< program name or path
    /// Tells a finished frame from a broken one (render/frame_check.h);
    /// empty: render/png_check.h's pngIsWhole.
    FrameCheck frameCheck;
    /// Called once, on the runner's thread, when every frame left has a
    /// process and no more processes render than there are cores: from then on
    /// cores fall idle until the run ends. `flypath render` starts loading the
    /// image module then (0.35 CPU-s), for its report page and assembly, so
    /// that it is loaded by the time the frames are done. Empty: nothing.
    std::function<void()> whenCoresFallIdle;
};

}  // namespace flypath
