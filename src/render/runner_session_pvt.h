#pragma once
/// Private to the render runner (OpenImageIO's `*_pvt.h` convention): the
/// state of one call of RenderRunner::run, shared by the files that each hold
/// one of its concerns:
///   runner_plan.cpp      what to render: scenes written, unchanged frames
///                        skipped, identical ones reused
///   runner_launch.cpp    chunks taken from the queue and their processes
///                        started
///   runner_outcomes.cpp  a frame accepted, failed or retried; a process's
///                        exit
///   runner_subframes.cpp a motion-blurred frame made from its sub-frames
///   runner_stopping.cpp  timeouts, --fail-fast and the end of a run
///   runner_loop.cpp      the session's run(): the poll loop and the report
/// Nothing outside src/render/runner_*.cpp and render_runner.cpp includes it.

#include <chrono>
#include <deque>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "core/child_process.h"
#include "core/usable_cpus.h"
#include "render/closed_file_watch.h"
#include "render/failure_policy.h"
#include "render/frame_verifier.h"
#include "render/interrupt_signals.h"
#include "render/manifest.h"
#include "render/output_layout.h"
#include "render/progress.h"
#include "render/render_runner.h"

namespace flypath {

namespace runner_detail {

using Clock = std::chrono::steady_clock;

/// How often the poll loop wakes at the latest: often enough to redraw the
/// progress bar (and its frames per second) smoothly, else once a second.
inline constexpr auto kBarRedrawInterval = std::chrono::milliseconds(250);
inline constexpr auto kIdleWakeInterval = std::chrono::milliseconds(1000);
/// Without pidfds a process's exit cannot be polled: the loop looks this often.
inline constexpr auto kExitPollInterval = std::chrono::milliseconds(10);
/// How long a process gets to exit on SIGTERM before SIGKILL.
inline constexpr auto kStopGrace = std::chrono::milliseconds(2000);
/// The space a frame needs, probed before it is blamed for a full disk:
/// an uncompressed RGB frame plus this much, and never more than the cap.
inline constexpr std::uintmax_t kFrameSpaceSlackBytes = 64 << 10;
inline constexpr std::uintmax_t kFrameSpaceCapBytes = 64 << 20;

double secondsSince(Clock::time_point start);

/// A frame waiting for a process: its job index and which attempt is next
/// (2: a retry, which always renders alone).
struct QueuedFrame {
    size_t job = 0;
    int attempt = 1;
};

/// Frames taken from the queue for one process: job indices in chunk order.
struct TakenChunk {
    std::vector<size_t> jobs;
    int attempt = 1;
};

/// One process at work on a chunk of frames (render/render_backend.h). Its
/// frames finish in order: `done` of them are in place.
struct RunningChunk {
    /// Starts `launch.process` for `taken`; `launch.images` must name one
    /// image per frame of the chunk (an internal error otherwise).
    RunningChunk(TakenChunk taken, ChunkLaunch launch);

    std::vector<size_t> jobs;                   ///< job indices, in chunk order
    std::vector<std::filesystem::path> images;  ///< where each frame's image appears
    std::vector<bool> closed;                   ///< the backend has closed that image
    /// Motion blur: per frame, the sub-frame images the runner averages into
    /// `images` (ChunkLaunch::subframeImages; empty for sharp frames), and which
    /// of them are closed.
    std::vector<std::vector<std::filesystem::path>> subframes;
    std::vector<std::vector<bool>> subframeClosed;
    size_t done = 0;  ///< frames moved into place (a prefix)
    int attempt = 1;  ///< 2: a retry (always one frame)
    ChildProcess child;
    Clock::time_point started;
    Clock::time_point frameStarted;  ///< the process start, then each frame's close
    double cpuAtFrameStart = 0.0;    ///< the process's CPU seconds then
    Clock::time_point exited;        ///< when flypath saw the process exit
    /// poll() reported the process's exit descriptor readable: worth a
    /// wait4. A process without one (no pidfds) is always asked.
    bool exitReported = false;

    /// Every image is written: the process only shuts down from here on.
    bool allWritten() const { return done == jobs.size(); }
};

/// Whose fault a failure is, for the failure policy (render/failure_policy.h).
enum class Blame {
    NotTheScene,  ///< a crash, a timeout, a full disk, a file that cannot move
    Scene,        ///< the renderer's log blames the scene: every frame would fail
};

/// Which running chunks handleExited asks about.
enum class ExitedChunks {
    Reported,  ///< only those whose exit poll() reported (one wait4 each)
    All,       ///< every one
};

/// Frame number -> hash of one manifest, for `reuseFrom`, and its frames' check.
struct ReuseSource {
    std::filesystem::path outDir;
    RenderManifest manifest;
    FrameVerifier frames;
};

}  // namespace runner_detail

/// One call of RenderRunner::run. plan() writes every frame's scene and
/// decides what to render (unchanged frames are skipped, identical ones
/// reused); render() keeps processes at work on chunks until the queue is done
/// or a signal comes; report() counts the outcomes.
class RenderRunner::Session {
  public:
    using Clock = runner_detail::Clock;
    using QueuedFrame = runner_detail::QueuedFrame;
    using TakenChunk = runner_detail::TakenChunk;
    using RunningChunk = runner_detail::RunningChunk;
    using Blame = runner_detail::Blame;
    using ExitedChunks = runner_detail::ExitedChunks;
    using ReuseSource = runner_detail::ReuseSource;

    Session(const RenderRunner& runner, const std::vector<FrameJob>& jobs,
            std::filesystem::path outDir, std::ostream& out, std::ostream& err);

    /// runner_loop.cpp
    RenderReport run();

  private:
    // --- Planning (runner_plan.cpp) --------------------------------------
    void plan();
    /// The outcome of one job before anything renders: its scene written,
    /// then skipped, reused or queued.
    /// `recordNow` gets the entries to commit before anything renders: frames reused,
    /// and skipped frames checked in full whose stamp is new (render/frame_verifier.h).
    void planFrame(size_t i, const RenderManifest& manifest, const std::vector<ReuseSource>& reuse,
                   std::map<int, ManifestEntry>& recordNow, int& unchanged);
    std::vector<ReuseSource> reuseSources() const;
    void beginProgress(int unchanged);
    /// Job `i`'s content hash, worked out on first use.
    const std::string& hashOf(size_t i);
    /// The injected frame check at this run's size.
    bool readsBack(const std::filesystem::path& image) const;
    /// Links (or copies) the frame from a `reuseFrom` OUTDIR whose manifest
    /// has the same hash and whose image reads back.
    bool reuseFrame(const std::vector<ReuseSource>& sources, size_t i);

    // --- Chunks and their processes (runner_launch.cpp) ------------------
    /// Frames for the next chunk: --chunk-frames, else chunk_size.h's rule,
    /// asked again for every chunk.
    int chunkFrames() const;
    /// Frames queued, and those of running chunks not yet in place.
    int unfinishedFrames() const;
    /// Processes still rendering: one that has written all its images and
    /// only shuts down does not count against -j (up to twice -j alive).
    int rendering() const;
    void startWhileRoom();
    /// The next chunk from the queue: the first waiting frame, then as many
    /// of the following first attempts as the chunk size and the backend
    /// allow. A retry renders alone.
    TakenChunk takeChunk();
    void startChunk(TakenChunk taken);
    ChunkRequest chunkRequest(const TakenChunk& taken);
    /// Each frame's log is a hard link to the chunk's `log`.
    void linkFrameLogs(const TakenChunk& taken, const std::filesystem::path& log);

    // --- Frame outcomes (runner_outcomes.cpp) ----------------------------
    /// Marks the images the watch reports closed, then moves every chunk's
    /// closed frames into place, in order.
    void acceptClosedImages();
    /// Motion blur (runner_subframes.cpp): marks `name` closed if it is one of
    /// a running frame's sub-frames.
    void noteClosedSubframe(const std::string& name);
    /// Writes the image of every frame of `chunk` whose sub-frames are all
    /// closed (or, once the process has exited, all exist) as their average,
    /// removes them and marks the image closed.
    void averageFinishedSubframes(RunningChunk& chunk, bool processExited);
    /// The chunk's next frame has a closed image: checked, renamed into place
    /// and due for the manifest. False (nothing done) when the image does not
    /// read back; the process's exit decides then.
    bool acceptFrame(RunningChunk& chunk);
    /// Handles the chunks whose process has exited.
    void handleExited(ExitedChunks which);
    /// The process has exited: frames whose images read back are kept (the
    /// watch may have missed a close), the first frame without one failed,
    /// the later ones are queued again one frame per process.
    void finishChunk(RunningChunk& chunk);
    /// The chunk's frame `k` did not finish: `why`. A first attempt whose
    /// log does not blame the scene is tried once more, alone.
    void failOrRetry(RunningChunk& chunk, size_t k, const std::string& why);
    /// The first of `jobs[from..]` fails with `why`, the later ones are
    /// queued again (first attempts, one per process, at the front in order).
    void failFirstRequeueRest(const std::vector<size_t>& jobs, size_t from, std::string why);
    /// Queues `jobs[from..]` again, at the front of the queue and in order.
    void requeue(const std::vector<size_t>& jobs, size_t from);
    /// Removes the images of the chunk's frames that are not in place.
    static void removeImages(const RunningChunk& chunk);
    /// The reason when frames/ has no room for another frame ("No space left
    /// on device").
    std::optional<std::string> framesOutOfSpace() const;
    /// Out of space: no new frame starts (each would fail the same way).
    void stopForLackOfSpace();
    void fail(FrameResult& result, std::string why, Blame blame);

    // --- Timeouts and stopping (runner_stopping.cpp) ---------------------
    bool hasTimeout() const { return options_.frameTimeoutSeconds > 0.0; }
    Clock::duration timeout() const;
    /// Chunks whose current frame is over its timeout are stopped (all under
    /// one grace period): that frame fails, the rest are queued again.
    void stopTimedOut();
    /// Stops every process still running, all at once under one grace period
    /// (16 children that each take a second to exit take a second, not 16),
    /// and removes the images they did not finish.
    void stopAll();
    /// The end, or an interruption: keep every frame whose image is closed,
    /// give the processes that only shut down a grace period to exit, stop
    /// the others, and leave no partial frame behind.
    void keepFinishedAndStop();
    /// Finished frames to the manifest (render/manifest.h's
    /// BatchedManifestWriter: at most a second late unless `when` is Now).
    void commitPending(ManifestFlush when);

    // --- The loop (runner_loop.cpp) -------------------------------------
    void render();
    /// Sleeps until a process exits or closes an image, a signal comes, a
    /// timeout falls due, or the progress bar wants redrawing.
    void waitForEvents();
    /// RenderOptions::whenCoresFallIdle, once.
    void noteCoresFallingIdle();
    RenderReport report();

    const RenderRunner& runner_;
    const RenderBackend& backend_;
    const RenderOptions& options_;
    const RenderSetup& setup_;
    const std::vector<FrameJob>& jobs_;
    const std::filesystem::path outDir_;
    const OutputLayout layout_;
    std::ostream& err_;
    const Clock::time_point start_ = Clock::now();
    InterruptSignals signals_;
    RenderProgress progress_;
    FailurePolicy failurePolicy_{options_.keepGoing};
    const UsableCpus cpus_;
    const int cores_;  ///< CPUs flypath may use (core/usable_cpus.h)
    const int maxJobs_;
    bool coresFallingIdle_ = false;  ///< whenCoresFallIdle was called
    double measuredFrameCpu_ = 0.0;  ///< from the manifest of an earlier run
    double measuredCpuTotal_ = 0.0;  ///< CPU of the frames this run finished
    int measuredFrames_ = 0;
    RenderReport report_;
    /// The backend's files for this run (render_backend.h); outlives every
    /// process of the run.
    std::unique_ptr<BackendRun> backendRun_;
    std::string backendRunFailure_;  ///< why backendRun_ could not be made

    std::deque<QueuedFrame> queue_;
    bool stopStarting_ = false;
    std::vector<RunningChunk> running_;
    std::optional<ClosedFileWatch> closedFiles_;  ///< from render(): frames/ must exist
    BatchedManifestWriter manifest_{outDir_, options_.lockFreeManifest};
    /// This run's frames in place: trusted by their stamp, or checked (made by plan()).
    std::optional<FrameVerifier> frameVerifier_;
    bool manifestWarned_ = false;  ///< a manifest write failed (said once)
    bool outOfSpace_ = false;      ///< a frame failed for lack of space
};

}  // namespace flypath
