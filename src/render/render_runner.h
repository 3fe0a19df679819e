#pragma once
/// The parallel, resumable render runner: per-frame POV-Ray scenes in, checked
/// PNG frames out.
///
/// The output folder's layout is render/output_layout.h's. povray runs with
/// OUTDIR as its working directory and the scene's folder as its include path
/// (+L), which keeps reads and writes inside what Debian's povray.conf
/// permits for a scene kept where the user may read.
///
/// A frame's content hash (FNV-1a 64, render/content_hash.h) covers the
/// emitted scene text, every file the path's scene reaches that can be
/// resolved (pov/scene_dependencies.h: the scene, its `#include`s relative to
/// its folder and POV-Ray's library path, image maps, fonts) by content and
/// by portable name (relative to the scene's folder or the library path:
/// portableDependencyName), the image options passed to povray (size,
/// antialiasing, clock) and povray's identity (its version line and content,
/// PovrayTool). No absolute path goes in: an OUTDIR rendered on one node is
/// unchanged (`rendered 0`) on another that mounts the same inputs elsewhere. A rerun renders only
/// frames whose hash changed or whose PNG is missing or unreadable. The thread count and -j do not
/// change pixels and are not hashed.
///
/// Reuse by other commands: `flypath compare` renders one path under several
/// orientation modes into one OUTDIR per mode; passing the earlier modes'
/// OUTDIRs as `RenderOptions::reuseFrom` hard-links (or copies) any frame
/// whose hash matches one there instead of rendering it again. Golden tests
/// render a few frames at a tiny size with `frames` and `size`, or run
/// arbitrary scene text through `RenderRunner::run` with their own FrameJobs.

#include <filesystem>
#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

#include "core/child_process.h"
#include "core/error.h"
#include "path/camera_path.h"
#include "render/frame_jobs.h"
#include "render/povray.h"
#include "render/render_options.h"

namespace flypath {

enum class FrameOutcome {
    Rendered,  ///< povray ran and the frame is in place
    Skipped,   ///< unchanged since the last run: nothing to do
    Reused,    ///< linked from a `reuseFrom` OUTDIR
    Failed,    ///< see `failure`, `exit` and `errorLines`
    NotRun,    ///< interrupted, or --fail-fast stopped before it
};

struct FrameResult {
    int frame = 0;
    std::string hash;  ///< content hash (16 hex digits)
    FrameOutcome outcome = FrameOutcome::NotRun;
    std::filesystem::path image;          ///< OUTDIR/frames/frame_NNNN.png
    std::filesystem::path log;            ///< OUTDIR/logs/frame_NNNN.log (when povray ran)
    ExitStatus exit;                      ///< povray's last exit status (when it ran)
    int attempts = 0;                     ///< povray runs: 2 after a retried failure
    double wallSeconds = 0.0;             ///< of the last attempt
    std::string failure;                  ///< why it failed, in words (Failed only)
    std::vector<std::string> errorLines;  ///< POV-Ray's first error messages
    /// A first attempt that failed without blaming the scene (a crash, or
    /// povray's exit code 1 with no parse error) is tried once more: why it
    /// failed, and its log, kept as logs/frame_NNNN.attempt1.log.
    std::string firstAttemptFailure;
    std::filesystem::path firstAttemptLog;
};

struct RenderReport {
    int rendered = 0;
    int skipped = 0;  ///< unchanged frames, including `reused`
    int reused = 0;
    int failed = 0;
    bool interrupted = false;  ///< SIGINT/SIGTERM stopped the run
    double wallSeconds = 0.0;
    double cpuSeconds = 0.0;          ///< povray's CPU time over all attempts
    std::vector<FrameResult> frames;  ///< one per job, in job order

    /// Exactly `rendered N, skipped M, failed K`: the last line of
    /// `flypath render`, read by scripts.
    std::string summaryLine() const;
    /// Interrupted (130), else FramesFailed (3) when any frame failed, else Ok.
    ExitCode exitCode() const;
};

/// Runs povray for a list of jobs. Construction finds povray (throws
/// Error(ToolMissing) with the install command) and hashes the scene's files
/// (throws Error(BadInput) when the scene does not exist).
class RenderRunner {
  public:
    RenderRunner(RenderSetup setup, RenderOptions options);

    /// The frame's content hash as the manifest records it.
    std::string contentHash(const FrameJob& job) const;

    /// Writes the scene files, skips unchanged frames, renders the rest with up
    /// to `jobs` povray processes, checks each finished frame and records it in
    /// the manifest (within about 3 s: a SIGKILL may lose that much, an
    /// interruption by SIGINT/SIGTERM keeps it), and returns what happened.
    /// Progress goes to `out`, failures to `err`. On SIGINT/SIGTERM the
    /// children are stopped, their temporaries removed, and the report says
    /// `interrupted`. Throws Error only for problems that concern the whole
    /// run (OUTDIR not writable).
    RenderReport run(const std::vector<FrameJob>& jobs, const std::filesystem::path& outDir,
                     std::ostream& out, std::ostream& err) const;

    const RenderSetup& setup() const { return setup_; }
    const RenderOptions& options() const { return options_; }

  private:
    class Session;  ///< one call of run(), in render_runner.cpp
    RenderSetup setup_;
    RenderOptions options_;
    PovrayTool povray_;
    std::string invariantHash_;  ///< scene files, options, povray identity
};

/// frameJobs + RenderRunner::run: renders `poses` of `path` into `outDir`.
RenderReport renderPath(const CameraPath& path, const std::vector<Pose>& poses,
                        const std::filesystem::path& outDir, const RenderOptions& options,
                        std::ostream& out, std::ostream& err);

}  // namespace flypath
