#pragma once
/// The parallel, resumable render runner: per-frame scenes in, checked PNG
/// frames out. The renderer is behind render/render_backend.h (POV-Ray:
/// render/povray/povray_backend.h); the runner schedules chunks of frames onto
/// processes and keeps every promise per frame.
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
/// PovrayTool): the backend's invariantHash and imageOptions. No absolute
/// path goes in: an OUTDIR rendered on one node is unchanged (`rendered 0`)
/// on another that mounts the same inputs elsewhere.
/// A rerun renders only frames whose hash changed or whose PNG is missing or
/// unreadable. The thread count, -j and the chunking do not change pixels and
/// are not hashed: a frame rendered in a chunk is skipped by a run of one
/// frame per process, and the other way round.
///
/// Chunks: a process renders a run of frames (render_backend.h gives the
/// contract, chunk_size.h the rule for their size). Every promise stays per
/// frame: a frame is checked, renamed and recorded as soon as its image is
/// closed; when a process fails, the frames it finished are kept, the frame
/// it was at fails (or is tried once more, alone) and the later ones are
/// queued again one per process; an interrupt keeps every finished frame.
/// A chunk's output goes to logs/chunk_FFFF-LLLL.log, and each of its frames'
/// logs/frame_NNNN.log is a hard link to it (a frame rendered alone later
/// gets its own file again).
///
/// Reuse by other commands: `flypath compare` renders one path under several
/// orientation modes into one OUTDIR per mode; passing the earlier modes'
/// OUTDIRs as `RenderOptions::reuseFrom` hard-links (or copies) any frame
/// whose hash matches one there instead of rendering it again. Golden tests
/// render a few frames at a tiny size with `frames` and `size`, or run
/// arbitrary scene text through `RenderRunner::run` with their own FrameJobs.

#include <filesystem>
#include <iosfwd>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/child_process.h"
#include "core/error.h"
#include "path/camera_path.h"
#include "render/frame_jobs.h"
#include "render/render_backend.h"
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
    /// An earlier frame of the run failed with the same error lines (printed
    /// once, there); -1 otherwise (render/failure_policy.h).
    int sameErrorAsFrame = -1;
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

/// Renders a list of jobs through a backend. Construction checks the scene
/// and size (Error(BadInput)). The backend comes from render/renderer.h's
/// makeBackend (the POV-Ray backend finds povray, Error(ToolMissing) with the
/// install command, and hashes the scene's files).
class RenderRunner {
  public:
    /// With `backend` (render/render_backend.h), which must not be null.
    RenderRunner(RenderSetup setup, RenderOptions options,
                 std::shared_ptr<const RenderBackend> backend);

    /// The frame's content hash as the manifest records it.
    std::string contentHash(const FrameJob& job) const;

    /// Writes the scene files, skips unchanged frames, renders the rest in
    /// chunks (RenderOptions::chunkFrames) with up to `jobs` processes, checks
    /// each frame as soon as its image is closed, moves it into place and
    /// records it in the manifest (within about a second: a SIGKILL may lose
    /// that much, an interruption by SIGINT/SIGTERM keeps it), and returns
    /// what happened. Progress goes to `out`, failures to `err`. On
    /// SIGINT/SIGTERM the children are stopped, their temporaries removed, and
    /// the report says `interrupted`. Throws Error only for problems that
    /// concern the whole run (OUTDIR not writable).
    RenderReport run(const std::vector<FrameJob>& jobs, const std::filesystem::path& outDir,
                     std::ostream& out, std::ostream& err) const;

    const RenderSetup& setup() const { return setup_; }
    const RenderOptions& options() const { return options_; }
    const RenderBackend& backend() const { return *backend_; }

  private:
    class Session;  ///< one call of run(), in runner_session_pvt.h
    RenderSetup setup_;
    RenderOptions options_;
    std::shared_ptr<const RenderBackend> backend_;
};

}  // namespace flypath
