#include "render/render_runner.h"

#include <poll.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <deque>
#include <map>
#include <optional>
#include <ostream>
#include <system_error>

#include "core/atomic_file.h"
#include "core/disk_space.h"
#include "core/usable_cpus.h"
#include "pov/scene_dependencies.h"
#include "render/chunk_size.h"
#include "render/closed_file_watch.h"
#include "render/content_hash.h"
#include "render/failure_policy.h"
#include "render/interrupt_signals.h"
#include "render/manifest.h"
#include "render/output_layout.h"
#include "render/png_check.h"
#include "render/povray_backend.h"
#include "render/progress.h"

namespace flypath {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

std::string RenderReport::summaryLine() const {
    return "rendered " + std::to_string(rendered) + ", skipped " + std::to_string(skipped) +
           ", failed " + std::to_string(failed);
}

ExitCode RenderReport::exitCode() const {
    if (interrupted)
        return ExitCode::Interrupted;
    if (failed > 0)
        return ExitCode::FramesFailed;
    return ExitCode::Ok;
}

namespace {

double secondsSince(Clock::time_point start) {
    return std::chrono::duration<double>(Clock::now() - start).count();
}

/// Frame number -> hash of one manifest, for `reuseFrom`.
struct ReuseSource {
    fs::path outDir;
    RenderManifest manifest;
};

}  // namespace

RenderRunner::RenderRunner(RenderSetup setup, RenderOptions options)
    : RenderRunner(setup, options, nullptr) {}

RenderRunner::RenderRunner(RenderSetup setup, RenderOptions options,
                           std::shared_ptr<const RenderBackend> backend)
    : setup_(std::move(setup)), options_(std::move(options)), backend_(std::move(backend)) {
    std::error_code ec;
    if (!fs::is_regular_file(setup_.sceneFile, ec)) {
        throw Error(ExitCode::BadInput,
                    "scene file '" + setup_.sceneFile.string() + "' does not exist");
    }
    if (setup_.width <= 0 || setup_.height <= 0) {
        throw Error(ExitCode::BadInput, "image size must be positive");
    }
    if (!options_.frameCheck)
        options_.frameCheck = pngIsWhole;
    if (!backend_)
        backend_ = std::make_shared<PovrayBackend>(setup_, options_);
}

std::string RenderRunner::contentHash(const FrameJob& job) const {
    ContentHash hash;
    hash.addField(backend_->invariantHash());
    hash.addField(job.sceneText);
    for (const std::string& option : backend_->imageOptions(job))
        hash.addField(option);
    return hash.hex();
}

namespace {

/// One process at work on a chunk of frames (render/render_backend.h). Its
/// frames finish in order: `done` of them are in place.
struct RunningChunk {
    std::vector<size_t> jobs;      ///< job indices, in chunk order
    std::vector<fs::path> images;  ///< where each frame's image appears
    std::vector<bool> closed;      ///< the backend has closed that image
    size_t done = 0;               ///< frames moved into place (a prefix)
    int attempt = 1;               ///< 2: a retry (always one frame)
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

}  // namespace

/// One call of RenderRunner::run. plan() writes every frame's scene and
/// decides what to render (unchanged frames are skipped, identical ones
/// reused); render() keeps processes at work on chunks until the queue is done
/// or a signal comes; report() counts the outcomes.
class RenderRunner::Session {
  public:
    Session(const RenderRunner& runner, const std::vector<FrameJob>& jobs, fs::path outDir,
            std::ostream& out, std::ostream& err)
        : runner_(runner),
          backend_(*runner.backend_),
          options_(runner.options_),
          setup_(runner.setup_),
          jobs_(jobs),
          outDir_(std::move(outDir)),
          layout_(outDir_, options_.naming.value_or(FrameNaming{})),
          err_(err),
          progress_(options_.progress, out, err),
          cpus_(usableCpus()),
          cores_(cpus_.count),
          maxJobs_(options_.jobs > 0 ? options_.jobs : kDefaultProcessesPerCore * cores_) {}

    RenderReport run() {
        layout_.create();
        layout_.removeStaleTemporaries();
        try {
            backendRun_ = backend_.beginRun(layout_);
        } catch (const Error& e) {
            backendRunFailure_ = e.what();  // each frame fails with it (a full disk)
        }
        err_ << capNote("--threads", options_.threadsPerProcess, cpus_);
        plan();
        render();
        if (outOfSpace_) {
            err_ << "flypath: " << layout_.root().string()
                 << " is out of space: no more frames were started; free some and run the same "
                    "command to resume\n";
        }
        return report();
    }

  private:
    // --- Planning -------------------------------------------------------

    void plan() {
        RenderManifest manifest;
        try {
            manifest = loadOutputManifest(outDir_);
        } catch (const UnknownManifestVersion&) {
            throw;  // refused before anything is rendered or overwritten
        } catch (const Error& e) {
            err_ << "flypath: warning: " << e.what() << "; rendering every frame again\n";
        }
        const std::string dropped = describeDroppedEntries(manifest, manifestFile(outDir_));
        if (!dropped.empty())
            err_ << "flypath: warning: " << dropped << "\n";
        std::vector<ReuseSource> reuse;
        for (const fs::path& dir : options_.reuseFrom) {
            try {
                reuse.push_back({dir, RenderManifest::load(manifestFile(dir))});
            } catch (const Error&) {
                // An unreadable manifest there only means nothing to reuse from it.
            }
        }

        report_.frames.resize(jobs_.size());
        for (size_t i = 0; i < jobs_.size(); ++i) {
            report_.frames[i].frame = jobs_[i].frame;
            report_.frames[i].image = layout_.image(jobs_[i].frame);
        }
        int unchanged = 0;
        std::map<int, ManifestEntry> reusedEntries;
        for (size_t i = 0; i < jobs_.size(); ++i) {
            if (signals_.take() != 0)
                report_.interrupted = true;
            if (report_.interrupted)
                break;
            const FrameJob& job = jobs_[i];
            FrameResult& result = report_.frames[i];
            try {
                writeFileAtomically(backend_.sceneFile(layout_, job.frame), job.sceneText);
            } catch (const Error& e) {
                // A full disk fails the frame, not the run: the summary still comes.
                result.outcome = FrameOutcome::Failed;
                result.failure = e.what();
                if (framesOutOfSpace())
                    outOfSpace_ = stopStarting_ = true;
                continue;
            }

            // A frame's hash is worked out when something is compared with it:
            // a first render starts its frames without waiting for povray's
            // identity (PovrayBackend::invariantHash).
            const ManifestEntry* entry = manifest.find(job.frame);
            if (!options_.force && entry && entry->hash == hashOf(i) && readsBack(result.image)) {
                result.outcome = FrameOutcome::Skipped;
                ++unchanged;
            } else if (reuseFrame(reuse, i)) {
                reusedEntries[job.frame] = {result.hash, 0.0};
                result.outcome = FrameOutcome::Reused;
            } else {
                queue_.emplace_back(i, 1);
            }
        }
        if (!reusedEntries.empty())
            manifestWriter_.commit(reusedEntries);
        const int reusedCount = static_cast<int>(
            std::count_if(report_.frames.begin(), report_.frames.end(),
                          [](const FrameResult& r) { return r.outcome == FrameOutcome::Reused; }));
        const int unwritten = static_cast<int>(
            std::count_if(report_.frames.begin(), report_.frames.end(),
                          [](const FrameResult& r) { return r.outcome == FrameOutcome::Failed; }));
        progress_.begin(static_cast<int>(queue_.size()) + reusedCount + unwritten, unchanged);
        for (const FrameResult& r : report_.frames) {
            if (r.outcome == FrameOutcome::Reused || r.outcome == FrameOutcome::Failed)
                progress_.frameDone(r);
        }
        stopStarting_ = stopStarting_ || report_.interrupted;
        measuredFrameCpu_ = medianFrameCpu(manifest);
    }

    /// The median cpu_seconds of an earlier render's frames: what a frame
    /// costs, for the chunk rule. 0 when there is none.
    static double medianFrameCpu(const RenderManifest& manifest) {
        std::vector<double> seconds;
        for (const auto& [frame, entry] : manifest.frames()) {
            if (entry.cpuSeconds > 0.0)
                seconds.push_back(entry.cpuSeconds);
        }
        if (seconds.empty())
            return 0.0;
        std::nth_element(seconds.begin(), seconds.begin() + seconds.size() / 2, seconds.end());
        return seconds[seconds.size() / 2];
    }

    /// Frames for the next chunk: --chunk-frames, else chunk_size.h's rule,
    /// asked again for every chunk.
    int chunkFrames() const {
        if (options_.chunkFrames > 0)
            return options_.chunkFrames;
        const double frameCpu =
            measuredFrames_ > 0 ? measuredCpuTotal_ / measuredFrames_ : measuredFrameCpu_;
        return automaticChunkFrames(unfinishedFrames(), maxJobs_, backend_.processCosts(),
                                    frameCpu);
    }

    /// Frames queued, and those of running chunks not yet in place.
    int unfinishedFrames() const {
        size_t frames = queue_.size();
        for (const RunningChunk& chunk : running_)
            frames += chunk.jobs.size() - chunk.done;
        return static_cast<int>(frames);
    }

    /// Job `i`'s content hash, worked out on first use.
    const std::string& hashOf(size_t i) {
        std::string& hash = report_.frames[i].hash;
        if (hash.empty())
            hash = runner_.contentHash(jobs_[i]);
        return hash;
    }

    /// The injected frame check at this run's size.
    bool readsBack(const fs::path& image) const {
        return options_.frameCheck(image, setup_.width, setup_.height);
    }

    /// Links (or copies) the frame from a `reuseFrom` OUTDIR whose manifest
    /// has the same hash and whose image reads back.
    bool reuseFrame(const std::vector<ReuseSource>& sources, size_t i) {
        const FrameResult& result = report_.frames[i];
        for (const ReuseSource& source : sources) {
            const ManifestEntry* there = source.manifest.find(result.frame);
            const fs::path image =
                OutputLayout(source.outDir, layout_.naming()).image(result.frame);
            if (!there || there->hash != hashOf(i) || !readsBack(image))
                continue;
            const fs::path temporary = temporaryFileFor(result.image);
            std::error_code ec;
            fs::remove(temporary, ec);
            fs::create_hard_link(image, temporary, ec);
            if (ec)
                fs::copy_file(image, temporary, ec);
            if (!ec)
                fs::rename(temporary, result.image, ec);
            if (!ec)
                return true;
            fs::remove(temporary, ec);
        }
        return false;
    }

    // --- Rendering ------------------------------------------------------

    void render() {
        closedFiles_.emplace(layout_.framesDir());
        while (!report_.interrupted) {
            startWhileRoom();
            if (running_.empty())
                break;
            waitForEvents();
            if (report_.interrupted)
                break;
            // Frames whose images are closed are done (and free their slot)
            // before new chunks start and before exits are handled.
            acceptClosedImages();
            startWhileRoom();
            handleExited();
            stopTimedOut();
            noteCoresFallingIdle();
            // --fail-fast, or a scene that fails every frame: frames still
            // rendering are stopped, not awaited.
            if (stopStarting_ && (options_.failFast || failurePolicy_.stopped()))
                stopAll();
            commitPending(false);
            progress_.tick();
        }
        keepFinishedAndStop();
    }

    /// RenderOptions::whenCoresFallIdle, once: nothing left to start and no
    /// more processes rendering than cores (POV-Ray's polling leaves a core
    /// half idle under one process).
    void noteCoresFallingIdle() {
        if (coresFallingIdle_ || !options_.whenCoresFallIdle || !queue_.empty() ||
            rendering() > cores_)
            return;
        coresFallingIdle_ = true;
        options_.whenCoresFallIdle();
    }

    /// Processes still rendering: one that has written all its images and
    /// only shuts down does not count against -j (up to twice -j alive).
    int rendering() const {
        return static_cast<int>(
            std::count_if(running_.begin(), running_.end(),
                          [](const RunningChunk& c) { return !c.allWritten(); }));
    }

    void startWhileRoom() {
        while (!stopStarting_ && rendering() < maxJobs_ &&
               static_cast<int>(running_.size()) < 2 * maxJobs_ && !queue_.empty()) {
            startChunk(takeChunk());
        }
    }

    /// The next chunk from the queue: the first waiting frame, then as many
    /// of the following first attempts as the chunk size and the backend
    /// allow. A retry renders alone.
    std::pair<std::vector<size_t>, int> takeChunk() {
        const int size = chunkFrames();
        const auto [index, attempt] = queue_.front();
        queue_.pop_front();
        std::vector<size_t> chunk{index};
        if (attempt > 1)
            return {chunk, attempt};
        std::vector<const FrameJob*> run{&jobs_[index]};
        while (static_cast<int>(chunk.size()) < size && !queue_.empty() &&
               queue_.front().second == 1 &&
               backend_.canExtendChunk(run, jobs_[queue_.front().first])) {
            chunk.push_back(queue_.front().first);
            run.push_back(&jobs_[queue_.front().first]);
            queue_.pop_front();
        }
        return {chunk, attempt};
    }

    void startChunk(const std::pair<std::vector<size_t>, int>& taken) {
        const std::vector<size_t>& chunk = taken.first;
        const int attempt = taken.second;
        if (!backendRun_) {  // its files could not be written: no frame can render
            FrameResult& result = report_.frames[chunk.front()];
            if (framesOutOfSpace())
                outOfSpace_ = stopStarting_ = true;
            fail(result, backendRunFailure_, false);
            for (size_t k = chunk.size(); k-- > 1;)
                queue_.emplace_front(chunk[k], 1);
            return;
        }
        ChunkRequest request;
        request.outDir = outDir_;
        request.naming = layout_.naming();
        request.run = backendRun_.get();
        // --threads is capped at the CPUs flypath may use (capNote said so).
        request.threads = std::min(std::max(1, options_.threadsPerProcess), cores_);
        // The last wave: once every frame left has a process, the processes
        // started get a thread per core, so that the last few to finish still
        // keep every core busy. (Threads do not change the pixels, nor the
        // frame's hash.)
        if (static_cast<int>(queue_.size()) < maxJobs_)
            request.threads = std::max(request.threads, cores_);
        for (const size_t index : chunk) {
            const FrameJob& job = jobs_[index];
            request.frames.push_back(
                {job.frame, job.time,
                 backend_.sceneFile(OutputLayout({}, layout_.naming()), job.frame)});
            std::error_code ec;
            // A log of an earlier run may be a hard link to its chunk's log:
            // unlink it, never truncate it.
            fs::remove(layout_.log(job.frame), ec);
            if (attempt == 1)  // an earlier run's failed attempt: not this one's
                fs::remove(layout_.firstAttemptLog(job.frame), ec);
            FrameResult& result = report_.frames[index];
            result.log = layout_.log(job.frame);
            result.attempts = attempt;
        }
        const int first = jobs_[chunk.front()].frame;
        const int last = jobs_[chunk.back()].frame;
        const fs::path log = chunk.size() == 1 ? layout_.log(first) : layout_.chunkLog(first, last);
        try {
            ChunkLaunch launch = backend_.launch(request);
            launch.process.workingDir = outDir_;
            launch.process.outputFile = log;
            RunningChunk running{chunk,
                                 launch.images,
                                 std::vector<bool>(chunk.size(), false),
                                 0,
                                 attempt,
                                 ChildProcess(launch.process),
                                 Clock::now(),
                                 Clock::now(),
                                 0.0,
                                 Clock::time_point{},
                                 false};
            if (chunk.size() > 1) {
                for (const size_t index : chunk) {
                    std::error_code ec;
                    fs::create_hard_link(log, report_.frames[index].log, ec);
                    if (ec)  // no hard links here: the frame's log names the chunk's
                        report_.frames[index].log = log;
                }
            }
            running_.push_back(std::move(running));
        } catch (const Error& e) {
            fail(report_.frames[chunk.front()], e.what(), false);
            for (size_t k = chunk.size(); k-- > 1;)
                queue_.emplace_front(chunk[k], 1);
        }
    }

    /// Sleeps until a process exits or closes an image, a signal comes, a
    /// timeout falls due, or the progress bar wants redrawing.
    void waitForEvents() {
        std::vector<pollfd> fds;
        fds.push_back({signals_.fd(), POLLIN, 0});
        if (closedFiles_->fd() >= 0)
            fds.push_back({closedFiles_->fd(), POLLIN, 0});
        // Without inotify, frames are accepted when their process exits
        // (finishChunk); only a kernel without pidfds needs polling.
        bool pollable = true;
        Clock::time_point wakeUp =
            Clock::now() +
            std::chrono::milliseconds(options_.progress == ProgressStyle::Bar ? 250 : 1000);
        const size_t firstChild = fds.size();
        for (const RunningChunk& chunk : running_) {
            if (chunk.child.exitFd() >= 0) {
                fds.push_back({chunk.child.exitFd(), POLLIN, 0});
            } else {
                pollable = false;
            }
            if (hasTimeout() && !chunk.allWritten())
                wakeUp = std::min(wakeUp, chunk.frameStarted + timeout());
        }
        if (!pollable)
            wakeUp = std::min(wakeUp, Clock::now() + std::chrono::milliseconds(10));
        const auto wait =
            std::chrono::duration_cast<std::chrono::milliseconds>(wakeUp - Clock::now());
        const int waitMs = static_cast<int>(std::max<long long>(0, wait.count() + 1));
        if (::poll(fds.data(), static_cast<nfds_t>(fds.size()), waitMs) < 0 && errno != EINTR) {
            throw Error(ExitCode::IoError, "poll failed while waiting for the renderer");
        }
        size_t next = firstChild;
        for (RunningChunk& chunk : running_) {
            if (chunk.child.exitFd() < 0)
                chunk.exitReported = true;
            else if (fds[next++].revents != 0)
                chunk.exitReported = true;
        }
        if (signals_.take() != 0)
            report_.interrupted = true;
    }

    /// Marks the images the watch reports closed, then moves every chunk's
    /// closed frames into place, in order.
    void acceptClosedImages() {
        for (const std::string& name : closedFiles_->take()) {
            for (RunningChunk& chunk : running_) {
                for (size_t k = chunk.done; k < chunk.images.size(); ++k) {
                    if (chunk.images[k].filename() == name)
                        chunk.closed[k] = true;
                }
            }
        }
        for (RunningChunk& chunk : running_) {
            while (!chunk.allWritten() && chunk.closed[chunk.done] && acceptFrame(chunk))
                ;
        }
    }

    /// The chunk's next frame has a closed image: checked, renamed into place
    /// and due for the manifest. False (nothing done) when the image does not
    /// read back; the process's exit decides then.
    bool acceptFrame(RunningChunk& chunk) {
        const size_t k = chunk.done;
        FrameResult& result = report_.frames[chunk.jobs[k]];
        if (!readsBack(chunk.images[k]))
            return false;
        std::error_code ec;
        fs::rename(chunk.images[k], result.image, ec);
        ++chunk.done;
        const double cpu = chunk.child.cpuSecondsSoFar();
        result.wallSeconds = secondsSince(chunk.frameStarted);
        chunk.frameStarted = Clock::now();
        const double frameCpu = std::max(0.0, cpu - chunk.cpuAtFrameStart);
        chunk.cpuAtFrameStart = cpu;
        if (ec) {
            const std::string reason = ec.message();
            OutputLayout::removeFrameTemporaries(chunk.images[k]);
            fail(result, "cannot move the frame into '" + result.image.string() + "': " + reason,
                 false);
            return true;
        }
        pending_[result.frame] = {hashOf(chunk.jobs[k]), frameCpu};
        measuredCpuTotal_ += frameCpu;
        ++measuredFrames_;
        result.outcome = FrameOutcome::Rendered;
        failurePolicy_.frameSucceeded();
        progress_.frameDone(result);
        return true;
    }

    /// Handles the chunks whose process has exited: those poll() said so of
    /// (one wait4 each, not one per process and wake-up), or every one.
    void handleExited(bool onlyReported = true) {
        for (size_t i = 0; i < running_.size();) {
            if ((onlyReported && !running_[i].exitReported) || !running_[i].child.tryWait()) {
                ++i;
                continue;
            }
            RunningChunk chunk = std::move(running_[i]);
            running_.erase(running_.begin() + static_cast<long>(i));
            chunk.exited = Clock::now();
            finishChunk(chunk);
        }
    }

    /// The process has exited: frames whose images read back are kept (the
    /// watch may have missed a close), the first frame without one failed,
    /// the later ones are queued again one frame per process.
    void finishChunk(RunningChunk& chunk) {
        const ExitStatus& status = chunk.child.status();
        report_.cpuSeconds += status.cpuSeconds;
        while (!chunk.allWritten() && fs::exists(chunk.images[chunk.done]) && acceptFrame(chunk))
            ;
        if (chunk.allWritten())
            return;
        const size_t failed = chunk.done;
        FrameResult& result = report_.frames[chunk.jobs[failed]];
        result.exit = status;
        result.wallSeconds =
            std::chrono::duration<double>(chunk.exited - chunk.frameStarted).count();
        const std::string why =
            status.ok() ? backend_.name() + " exited 0 but '" + chunk.images[failed].string() +
                              "' did not read back as a whole " + std::to_string(setup_.width) +
                              "x" + std::to_string(setup_.height) + " image"
                        : backend_.name() + " " + status.describe();
        // Asked before the temporaries go (they hold the space the renderer got).
        const std::optional<std::string> full = framesOutOfSpace();
        requeueAfter(chunk, failed + 1);
        removeImages(chunk);
        if (full) {
            // Not the scene's fault, and another attempt would fail the same way.
            failForLackOfSpace(result, why + ": " + *full + " in " + layout_.framesDir().string());
            return;
        }
        failOrRetry(chunk, failed, why);
    }

    /// Queues the chunk's frames from `from` on again, one per process, at
    /// the front of the queue and in order.
    void requeueAfter(const RunningChunk& chunk, size_t from) {
        for (size_t k = chunk.jobs.size(); k-- > from;)
            queue_.emplace_front(chunk.jobs[k], 1);
    }

    /// Removes the images of the chunk's frames that are not in place.
    static void removeImages(const RunningChunk& chunk) {
        for (size_t k = chunk.done; k < chunk.images.size(); ++k)
            OutputLayout::removeFrameTemporaries(chunk.images[k]);
    }

    /// The chunk's frame `k` did not finish: `why`. A first attempt whose
    /// log does not blame the scene is tried once more, alone.
    void failOrRetry(RunningChunk& chunk, size_t k, const std::string& why) {
        FrameResult& result = report_.frames[chunk.jobs[k]];
        const std::string log =
            backendRun_->userFacingLog(tryReadWholeFile(result.log).value_or(""));
        const FailureDiagnosis diagnosis = backend_.diagnose(log, outDir_);
        if (chunk.attempt == 1 && !diagnosis.blamesScene) {
            // Not the scene's fault: a crash by signal, or a failure with no
            // parse error (seen once in CI: exit code 1, nothing in the log).
            // One more try; the failed attempt's log stays beside the new one.
            result.firstAttemptFailure = why;
            result.firstAttemptLog = layout_.firstAttemptLog(result.frame);
            std::error_code ec;
            fs::rename(result.log, result.firstAttemptLog, ec);
            if (ec)
                result.firstAttemptLog.clear();
            progress_.frameRetried(result);
            queue_.emplace_front(chunk.jobs[k], 2);
            return;
        }
        result.errorLines = diagnosis.errorLines;
        if (!diagnosis.refusal.empty()) {
            fail(result, diagnosis.refusal, true);
            return;
        }
        if (result.errorLines.empty()) {
            for (const std::string& line : lastLogLines(log))
                result.errorLines.push_back("log ends: " + line);
        }
        fail(result, why + (chunk.attempt > 1 ? " (second attempt)" : ""), diagnosis.blamesScene);
    }

    bool hasTimeout() const { return options_.frameTimeoutSeconds > 0.0; }
    Clock::duration timeout() const {
        return std::chrono::duration_cast<Clock::duration>(
            std::chrono::duration<double>(options_.frameTimeoutSeconds));
    }

    /// Chunks whose current frame is over its timeout are stopped (all under
    /// one grace period): that frame fails, the rest are queued again.
    void stopTimedOut() {
        if (!hasTimeout())
            return;
        std::vector<RunningChunk> timedOut;
        for (size_t i = 0; i < running_.size();) {
            if (running_[i].allWritten() || Clock::now() - running_[i].frameStarted < timeout()) {
                ++i;
                continue;
            }
            timedOut.push_back(std::move(running_[i]));
            running_.erase(running_.begin() + static_cast<long>(i));
        }
        stopChildren(children(timedOut), kStopGrace);
        for (RunningChunk& chunk : timedOut) {
            report_.cpuSeconds += chunk.child.status().cpuSeconds;
            FrameResult& result = report_.frames[chunk.jobs[chunk.done]];
            result.exit = chunk.child.status();
            result.wallSeconds = secondsSince(chunk.frameStarted);
            requeueAfter(chunk, chunk.done + 1);
            removeImages(chunk);
            char limit[32];
            std::snprintf(limit, sizeof limit, "%g", options_.frameTimeoutSeconds);
            fail(result, std::string("timed out after ") + limit + " s (--timeout)", false);
        }
    }

    /// How long a process gets to exit on SIGTERM before SIGKILL.
    static constexpr auto kStopGrace = std::chrono::milliseconds(2000);

    static std::vector<ChildProcess*> children(std::vector<RunningChunk>& chunks) {
        std::vector<ChildProcess*> all;
        for (RunningChunk& chunk : chunks)
            all.push_back(&chunk.child);
        return all;
    }

    /// The reason when frames/ has no room for another frame ("No space left
    /// on device"): room for an uncompressed RGB frame and 64 KiB is probed.
    std::optional<std::string> framesOutOfSpace() const {
        const std::uintmax_t frameBytes =
            3ull * static_cast<std::uintmax_t>(setup_.width) * setup_.height + 65536;
        return outOfSpaceReason(layout_.framesDir(),
                                std::min<std::uintmax_t>(frameBytes, 64 << 20));
    }

    /// A frame that failed for lack of space: no second attempt, and no new
    /// frame starts (each would fail the same way); those running finish.
    void failForLackOfSpace(FrameResult& result, std::string why) {
        outOfSpace_ = stopStarting_ = true;
        fail(result, std::move(why), false);
    }

    void fail(FrameResult& result, std::string why, bool sceneError) {
        result.outcome = FrameOutcome::Failed;
        result.failure = std::move(why);
        const FailureVerdict verdict =
            failurePolicy_.frameFailed(result.frame, sceneError, result.errorLines);
        result.sameErrorAsFrame = verdict.sameAsFrame;
        progress_.frameDone(result);
        if (verdict.stopRun) {
            err_ << failurePolicyStopMessage(failurePolicy_) << '\n';
            stopStarting_ = true;
        }
        if (options_.failFast)
            stopStarting_ = true;
    }

    /// Stops every process still running, all at once under one grace period
    /// (16 children that each take a second to exit take a second, not 16),
    /// and removes the images they did not finish.
    void stopAll() {
        stopChildren(children(running_), kStopGrace);
        for (RunningChunk& chunk : running_) {
            report_.cpuSeconds += chunk.child.status().cpuSeconds;
            removeImages(chunk);
        }
        running_.clear();
    }

    // Finished frames reach the manifest at most a second late: rewriting it
    // after every frame would cost O(frames^2) on long paths. A frame whose
    // entry is lost (SIGKILL within that second) is only rendered again.
    void commitPending(bool now) {
        if (pending_.empty())
            return;
        if (!now && Clock::now() - lastCommit_ < std::chrono::seconds(1))
            return;
        lastCommit_ = Clock::now();
        try {
            manifestWriter_.commit(pending_);
        } catch (const Error& e) {
            // The frames are in place; only their entries wait (tried again
            // each second; lost, they only cost a re-render).
            if (!manifestWarned_)
                err_ << "flypath: warning: " << e.what() << "; finished frames are kept\n";
            manifestWarned_ = true;
            if (framesOutOfSpace())
                outOfSpace_ = stopStarting_ = true;
            return;
        }
        pending_.clear();
    }

    /// The end, or an interruption: keep every frame whose image is closed,
    /// give the processes that only shut down a grace period to exit, stop
    /// the others, and leave no partial frame behind.
    void keepFinishedAndStop() {
        acceptClosedImages();
        std::vector<ChildProcess*> shuttingDown;
        for (RunningChunk& chunk : running_) {
            if (chunk.allWritten())
                shuttingDown.push_back(&chunk.child);
        }
        waitForChildren(shuttingDown, Clock::now() + kStopGrace);
        if (!report_.interrupted)
            handleExited(false);
        stopAll();
        layout_.removeOwnTemporaries();  // anything a renderer wrote under another name
        commitPending(true);
        progress_.end();
    }

    RenderReport report() {
        for (size_t i = 0; i < report_.frames.size(); ++i)
            hashOf(i);  // every frame's, rendered or not, for the caller
        for (const FrameResult& r : report_.frames) {
            switch (r.outcome) {
                case FrameOutcome::Rendered:
                    ++report_.rendered;
                    break;
                case FrameOutcome::Reused:
                    ++report_.reused;
                    ++report_.skipped;
                    break;
                case FrameOutcome::Skipped:
                    ++report_.skipped;
                    break;
                case FrameOutcome::Failed:
                    ++report_.failed;
                    break;
                case FrameOutcome::NotRun:
                    break;
            }
        }
        report_.wallSeconds = secondsSince(start_);
        return std::move(report_);
    }

    const RenderRunner& runner_;
    const RenderBackend& backend_;
    const RenderOptions& options_;
    const RenderSetup& setup_;
    const std::vector<FrameJob>& jobs_;
    const fs::path outDir_;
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

    std::deque<std::pair<size_t, int>> queue_;  ///< job index, attempt
    bool stopStarting_ = false;
    std::vector<RunningChunk> running_;
    std::optional<ClosedFileWatch> closedFiles_;  ///< from render(): frames/ must exist
    std::map<int, ManifestEntry> pending_;        ///< finished, not yet in the manifest
    ManifestWriter manifestWriter_{outDir_, options_.lockFreeManifest};
    bool manifestWarned_ = false;  ///< a manifest write failed (said once)
    bool outOfSpace_ = false;      ///< a frame failed for lack of space
    Clock::time_point lastCommit_ = Clock::now();
};

RenderReport RenderRunner::run(const std::vector<FrameJob>& jobs, const fs::path& outDir,
                               std::ostream& out, std::ostream& err) const {
    return Session(*this, jobs, outDir.empty() ? fs::path(".") : outDir, out, err).run();
}

RenderReport renderPath(const CameraPath& path, const std::vector<Pose>& poses,
                        const fs::path& outDir, const RenderOptions& options, std::ostream& out,
                        std::ostream& err) {
    const RenderRunner runner(renderSetup(path, options), options);
    return runner.run(frameJobs(path, poses, options), outDir, out, err);
}

}  // namespace flypath
