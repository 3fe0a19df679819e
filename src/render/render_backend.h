#pragma once
/// The seam between the render runner and a renderer.
///
/// The runner (render/render_runner.h) owns everything a frame's life needs
/// apart from making its pixels: planning and hashing, the manifest, the
/// scene files in OUTDIR/pov, scheduling processes, watching frames/ for
/// closed images (inotify), checking each image, moving it into place by an
/// atomic rename, retries, timeouts, interrupts and progress. A backend
/// knows one renderer: what identifies it and a frame's inputs (for the
/// content hash), which frames one process may render in a run, the command
/// that renders a run (a chunk) of frames, where each frame's image appears,
/// and how to read a failed process's log.
///
/// The contract, per chunk:
///   1. The runner asks canExtendChunk() frame by frame to build a chunk of up
///      to its chunk size (a retry is always a chunk of one frame).
///   2. launch() returns the process to start and, for every frame of the
///      chunk in order, the absolute path its image will be written to. Each
///      must be a file in OUTDIR/frames named as a temporary of this process
///      (core/atomic_file.h: `.tmp-PID`), so that a run killed with SIGKILL
///      leaves nothing a later run keeps. The runner starts the process with
///      OUTDIR as its working directory and its output into the chunk's log.
///   3. The renderer writes the images in chunk order and closes each when it
///      is complete. On each close the runner checks the image
///      (RenderOptions::frameCheck), renames it to frames/frame_NNNN.png and
///      records the frame in the manifest: a frame is done from then on,
///      whatever happens to the process later (a crash, a timeout, SIGINT).
///   4. When the process has exited, every frame without a finished image
///      has failed or was never reached: the first of them failed (the
///      runner asks diagnose() about the log), the later ones are queued
///      again, one frame per process. A process that exits 0 with a frame
///      missing fails that frame ("did not read back").
///   Motion blur (FrameJob::subframeTimes): a backend whose renderer cannot
///      blur may render each frame's sub-frames instead and name them in
///      ChunkLaunch::subframeImages (each a temporary of this process in
///      OUTDIR/frames, written in order and closed when complete). When a
///      frame's last sub-frame closes, the runner writes the frame's image
///      (`images`) as their average in linear light (render/subframe_average.h),
///      removes them, and goes on as in 3. Sub-frames are never frames: not in
///      the manifest, the counts or the progress; the runner removes those of a
///      frame that did not finish, as it removes a frame's image.
///   5. A frame's timeout runs from the previous frame's close (or the
///      process start, so a backend's start-up counts towards its first
///      frame): a stuck frame stops its process and fails, the rest are
///      queued again.
///
/// Cost model: processCosts() says what starting one process costs, so that
/// the runner's chunk rule (render/chunk_size.h) can weigh it
/// against the frames' own time: POV-Ray 3.7 starts in about 0.06 CPU-s and
/// shuts down in about 0.3 s of wall time; Blender 3.4 needs about 3.4 s
/// before its first frame.

#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "core/child_process.h"
#include "render/frame_jobs.h"
#include "render/output_layout.h"

namespace flypath {

/// What a backend keeps in OUTDIR for one run, shared by all its processes
/// (POV-Ray: the INI file that names the scene's folder, and a link to a
/// folder no INI can name). The runner holds it from before the first launch
/// until every process has exited; destroying it removes those files.
class BackendRun {
  public:
    virtual ~BackendRun() = default;
    /// A process's log with the names this run introduced (a link) replaced
    /// by the user's, so that messages name the user's files.
    virtual std::string userFacingLog(std::string log) const { return log; }
};

/// One frame of a chunk as the backend sees it.
struct ChunkFrame {
    int frame = 0;                        ///< FrameJob::frame
    double time = 0.0;                    ///< FrameJob::time
    std::filesystem::path scene;          ///< the frame's scene file, relative to OUTDIR
    std::vector<double> subframeTimes{};  ///< FrameJob::subframeTimes (empty: sharp)
};

/// A run of frames for one process.
struct ChunkRequest {
    std::vector<ChunkFrame> frames;   ///< at least one, in the order they render
    std::filesystem::path outDir;     ///< the working directory, absolute or as given
    FrameNaming naming;               ///< how OUTDIR's files are named (OutputLayout)
    int threads = 1;                  ///< render threads (never changes pixels)
    const BackendRun* run = nullptr;  ///< beginRun()'s object for this run
};

/// What the runner starts for a chunk.
struct ChunkLaunch {
    /// The process: argv and environment; the runner sets the working
    /// directory (OUTDIR) and the output file (the chunk's log).
    ChildProcess::Spec process;
    /// Per frame of the chunk, in order: where its image will be written
    /// (absolute, in OUTDIR/frames, a temporary of this process).
    std::vector<std::filesystem::path> images;
    /// Empty, or per frame of the chunk: the sub-frame images the renderer writes
    /// and the runner averages into that frame's `images` entry (contract above).
    std::vector<std::vector<std::filesystem::path>> subframeImages;
};

/// What a failed process's log says.
struct FailureDiagnosis {
    /// The renderer's first error messages, with file names usable from the
    /// user's folder (not only from OUTDIR); empty when it printed none.
    std::vector<std::string> errorLines;
    /// When the renderer's file I/O restrictions refused a file: the whole
    /// failure text (what was refused and where the restrictions live).
    std::string refusal;
    /// The scene itself is at fault (a parse error, a refused file): another
    /// attempt would fail the same way, so the frame is not tried again.
    bool blamesScene = false;
};

/// What one process costs apart from its frames (measured constants, see
/// the backend's header).
struct ProcessCosts {
    double startCpuSeconds = 0.0;   ///< CPU to start and stop one process
    double startWallSeconds = 0.0;  ///< wall time before the first frame starts
};

class RenderBackend {
  public:
    virtual ~RenderBackend() = default;

    /// The renderer's name for messages ("povray").
    virtual std::string name() const = 0;
    /// Hashed into every frame: the renderer's identity and every input all
    /// frames share (the scene's files). Computed once per run.
    virtual const std::string& invariantHash() const = 0;
    /// Hashed per frame next to its scene text, each handed to `add` in order: the
    /// options that determine its pixels (size, quality, clock, include path, a
    /// blurred frame's sub-frame clocks). Never file names or thread counts, nor the
    /// chunk a frame renders in. A callback, not a list: `flypath status` hashes a
    /// million frames, and a list of fresh strings was a quarter of a frame's hash.
    virtual void forEachImageOption(const FrameJob& job,
                                    const std::function<void(std::string_view)>& add) const = 0;
    /// forEachImageOption's options as a list.
    std::vector<std::string> imageOptions(const FrameJob& job) const {
        std::vector<std::string> options;
        forEachImageOption(job,
                           [&options](std::string_view option) { options.emplace_back(option); });
        return options;
    }
    /// Called once per run, before the first launch: writes what the run's
    /// processes share into `layout`'s OUTDIR. Throws Error when it cannot
    /// (a full disk); every frame of the run then fails with that message.
    virtual std::unique_ptr<BackendRun> beginRun(const OutputLayout& layout) const {
        (void)layout;
        return std::make_unique<BackendRun>();
    }
    /// Where the runner writes the frame's scene text (FrameJob::sceneText).
    virtual std::filesystem::path sceneFile(const OutputLayout& layout, int frame) const {
        return layout.scene(frame);
    }
    /// True when `next` may render in the same process after `run` (not
    /// empty, in chunk order). POV-Ray: the frames and times must stay
    /// arithmetic progressions.
    virtual bool canExtendChunk(const std::vector<const FrameJob*>& run,
                                const FrameJob& next) const = 0;
    /// The process that renders `chunk` and where its images appear. May write
    /// files the process reads (a driver scene) into OUTDIR. Throws Error
    /// when it cannot; the runner then fails the chunk's first frame.
    virtual ChunkLaunch launch(const ChunkRequest& chunk) const = 0;
    /// Reads the log of a process that failed (or exited 0 without an image).
    virtual FailureDiagnosis diagnose(const std::string& log,
                                      const std::filesystem::path& outDir) const = 0;
    virtual ProcessCosts processCosts() const = 0;
};

}  // namespace flypath
