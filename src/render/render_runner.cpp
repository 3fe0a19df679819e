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
#include "render/closed_file_watch.h"
#include "render/content_hash.h"
#include "render/interrupt_signals.h"
#include "render/manifest.h"
#include "render/output_layout.h"
#include "render/povray_library.h"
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

/// POV-Ray names files relative to its working directory (OUTDIR): make
/// them usable from where the user is.
std::vector<std::string> errorLinesFromLog(const std::string& log, const fs::path& outDir) {
    std::vector<std::string> lines = povrayErrorLines(log);
    const std::string relative = "File '" + OutputLayout().povDir().string() + "/";
    const std::string absolute = "File '" + OutputLayout(outDir).povDir().string() + "/";
    for (std::string& line : lines) {
        const size_t at = line.find(relative);
        if (at != std::string::npos)
            line.replace(at, relative.size(), absolute);
    }
    return lines;
}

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
    : setup_(std::move(setup)), options_(std::move(options)) {
    std::error_code ec;
    if (!fs::is_regular_file(setup_.sceneFile, ec)) {
        throw Error(ExitCode::BadInput,
                    "scene file '" + setup_.sceneFile.string() + "' does not exist");
    }
    if (setup_.width <= 0 || setup_.height <= 0) {
        throw Error(ExitCode::BadInput, "image size must be positive");
    }
    if (!options_.frameCheck) {
        throw Error(ExitCode::InternalError, "the render runner was given no frame check");
    }
    povray_ = findPovray(options_.povray);

    ContentHash hash;
    hash.addField("flypath-render-2");
    hash.addField(povray_.identity);
    // By content and portable name: the same inputs at another mount point hash alike.
    const std::vector<fs::path> library = povrayLibraryPaths();
    for (const fs::path& file : sceneDependencies(setup_.sceneFile, library)) {
        hash.addField(portableDependencyName(file, setup_.sceneFile, library));
        hash.addField(readWholeFile(file));
    }
    invariantHash_ = hash.hex();
}

std::string RenderRunner::contentHash(const FrameJob& job) const {
    ContentHash hash;
    hash.addField(invariantHash_);
    hash.addField(job.sceneText);
    for (const std::string& option : povrayImageOptions(frameCommand(setup_, options_, job))) {
        hash.addField(option);
    }
    return hash.hex();
}

namespace {

/// One povray process at work on one frame.
struct RunningFrame {
    size_t job = 0;
    int attempt = 1;
    ChildProcess child;
    fs::path temporary;  ///< absolute
    Clock::time_point started;
    Clock::time_point exited;  ///< when flypath saw povray's exit
    /// povray closed its output file: it only shuts down from here on.
    bool imageWritten = false;
};

}  // namespace

/// One call of RenderRunner::run. plan() writes every frame's scene and
/// decides what to render (unchanged frames are skipped, identical ones
/// reused); render() keeps povray processes at work until the queue is done
/// or a signal comes; report() counts the outcomes.
class RenderRunner::Session {
  public:
    Session(const RenderRunner& runner, const std::vector<FrameJob>& jobs, fs::path outDir,
            std::ostream& out, std::ostream& err)
        : runner_(runner),
          options_(runner.options_),
          setup_(runner.setup_),
          jobs_(jobs),
          outDir_(std::move(outDir)),
          layout_(outDir_),
          err_(err),
          progress_(options_.progress, out, err),
          cpus_(usableCpus()),
          cores_(cpus_.count),
          maxJobs_(options_.jobs > 0 ? options_.jobs : kDefaultProcessesPerCore * cores_) {}

    RenderReport run() {
        layout_.create();
        layout_.removeStaleTemporaries();
        try {
            library_.emplace(layout_, sceneFolder(setup_));
        } catch (const Error& e) {
            libraryFailure_ = e.what();  // each frame fails with it (a full disk)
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
            result.hash = runner_.contentHash(job);
            try {
                writeFileAtomically(layout_.scene(job.frame), job.sceneText);
            } catch (const Error& e) {
                // A full disk fails the frame, not the run: the summary still comes.
                result.outcome = FrameOutcome::Failed;
                result.failure = e.what();
                if (framesOutOfSpace())
                    outOfSpace_ = stopStarting_ = true;
                continue;
            }

            const ManifestEntry* entry = manifest.find(job.frame);
            if (!options_.force && entry && entry->hash == result.hash && readsBack(result.image)) {
                result.outcome = FrameOutcome::Skipped;
                ++unchanged;
            } else if (reuseFrame(reuse, result)) {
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
    }

    /// The injected frame check at this run's size.
    bool readsBack(const fs::path& image) const {
        return options_.frameCheck(image, setup_.width, setup_.height);
    }

    /// Links (or copies) the frame from a `reuseFrom` OUTDIR whose manifest
    /// has the same hash and whose image reads back.
    bool reuseFrame(const std::vector<ReuseSource>& sources, const FrameResult& result) const {
        for (const ReuseSource& source : sources) {
            const ManifestEntry* there = source.manifest.find(result.frame);
            const fs::path image = OutputLayout(source.outDir).image(result.frame);
            if (!there || there->hash != result.hash || !readsBack(image))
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
            if (!checkStarted_ && checksWanted()) {
                checkWaitingFrames();
                startWhileRoom();  // a check may have queued a second attempt
            }
            if (running_.empty())
                break;
            waitForEvents();
            if (report_.interrupted)
                break;
            takeExited();
            stopTimedOut();
            // New frames start before the exited ones are checked and moved,
            // so the cores do not wait for that bookkeeping.
            if (!exited_.empty()) {
                startWhileRoom();
                for (RunningFrame& frame : exited_)
                    checkLater(frame);
                exited_.clear();
            }
            if (stopStarting_ && options_.failFast)
                stopAll();  // --fail-fast: frames still rendering are stopped, not awaited
            commitPending(false);
            progress_.tick();
        }
        keepFinishedAndStop();
    }

    /// povray processes still rendering: those that have written their image
    /// and only shut down do not count against -j (up to twice -j alive).
    int rendering() const {
        return static_cast<int>(
            std::count_if(running_.begin(), running_.end(),
                          [](const RunningFrame& f) { return !f.imageWritten; }));
    }

    void startWhileRoom() {
        while (!stopStarting_ && rendering() < maxJobs_ &&
               static_cast<int>(running_.size()) < 2 * maxJobs_ && !queue_.empty()) {
            const auto [index, attempt] = queue_.front();
            queue_.pop_front();
            start(index, attempt);
        }
    }

    void start(size_t index, int attempt) {
        const FrameJob& job = jobs_[index];
        FrameResult& result = report_.frames[index];
        PovrayFrameCommand command = frameCommand(setup_, options_, job);
        command.threads = std::min(command.threads, cores_);  // capNote said so
        // The last wave: once every frame left has a process, the frames
        // started get a thread per core, so that the last few to finish still
        // keep every core busy. (Threads do not change the pixels, nor the
        // frame's hash.)
        if (static_cast<int>(queue_.size()) < maxJobs_)
            command.threads = std::max(command.threads, cores_);
        if (attempt == 1) {
            std::error_code ec;  // an earlier run's failed attempt: not this one's
            fs::remove(layout_.firstAttemptLog(job.frame), ec);
        }
        command.outputFile = OutputLayout().imageTemporary(job.frame);  // relative to OUTDIR
        if (!library_) {
            if (framesOutOfSpace())
                outOfSpace_ = stopStarting_ = true;
            fail(result, libraryFailure_);
            return;
        }
        command.libraryIni = library_->iniFile();
        ChildProcess::Spec spec;
        spec.argv.push_back(runner_.povray_.executable.string());
        for (std::string& arg : povrayArguments(command))
            spec.argv.push_back(std::move(arg));
        spec.workingDir = outDir_;
        spec.outputFile = layout_.log(job.frame);
        result.log = spec.outputFile;
        result.attempts = attempt;
        try {
            running_.push_back({index, attempt, ChildProcess(spec),
                                layout_.imageTemporary(job.frame), Clock::now(),
                                Clock::time_point{}, false});
        } catch (const Error& e) {
            fail(result, e.what());
        }
    }

    /// Sleeps until a povray exits or closes its image, a signal comes, a
    /// timeout or check falls due, or the progress bar wants redrawing.
    void waitForEvents() {
        std::vector<pollfd> fds;
        fds.push_back({signals_.fd(), POLLIN, 0});
        if (closedFiles_->fd() >= 0)
            fds.push_back({closedFiles_->fd(), POLLIN, 0});
        bool pollable = true;
        Clock::time_point wakeUp =
            Clock::now() +
            std::chrono::milliseconds(options_.progress == ProgressStyle::Bar ? 250 : 1000);
        for (const RunningFrame& frame : running_) {
            if (frame.child.exitFd() >= 0) {
                fds.push_back({frame.child.exitFd(), POLLIN, 0});
            } else {
                pollable = false;
            }
            if (hasTimeout())
                wakeUp = std::min(wakeUp, frame.started + timeout());
        }
        if (!unchecked_.empty())
            wakeUp = std::min(wakeUp, unchecked_.front().exited + kCheckDelay);
        if (!pollable)
            wakeUp = std::min(wakeUp, Clock::now() + std::chrono::milliseconds(10));
        const auto wait =
            std::chrono::duration_cast<std::chrono::milliseconds>(wakeUp - Clock::now());
        const int waitMs = static_cast<int>(std::max<long long>(0, wait.count() + 1));
        if (::poll(fds.data(), static_cast<nfds_t>(fds.size()), waitMs) < 0 && errno != EINTR) {
            throw Error(ExitCode::IoError, "poll failed while waiting for povray");
        }
        if (signals_.take() != 0) {
            report_.interrupted = true;
            return;
        }
        for (const std::string& name : closedFiles_->take()) {
            for (RunningFrame& frame : running_) {
                if (frame.temporary.filename() == name)
                    frame.imageWritten = true;
            }
        }
    }

    /// Moves the frames whose povray has exited from running_ to exited_.
    void takeExited() {
        for (size_t i = 0; i < running_.size();) {
            if (running_[i].child.tryWait()) {
                running_[i].exited = Clock::now();
                exited_.push_back(std::move(running_[i]));
                running_.erase(running_.begin() + static_cast<long>(i));
                continue;
            }
            ++i;
        }
    }

    bool hasTimeout() const { return options_.frameTimeoutSeconds > 0.0; }
    Clock::duration timeout() const {
        return std::chrono::duration_cast<Clock::duration>(
            std::chrono::duration<double>(options_.frameTimeoutSeconds));
    }

    /// Frames over their timeout are stopped (all under one grace period) and fail.
    void stopTimedOut() {
        if (!hasTimeout())
            return;
        std::vector<RunningFrame> timedOut;
        for (size_t i = 0; i < running_.size();) {
            if (Clock::now() - running_[i].started < timeout()) {
                ++i;
                continue;
            }
            timedOut.push_back(std::move(running_[i]));
            running_.erase(running_.begin() + static_cast<long>(i));
        }
        stopChildren(children(timedOut), kStopGrace);
        for (RunningFrame& frame : timedOut) {
            FrameResult& result = report_.frames[frame.job];
            result.exit = frame.child.status();
            result.wallSeconds = secondsSince(frame.started);
            OutputLayout::removeFrameTemporaries(frame.temporary);
            char limit[32];
            std::snprintf(limit, sizeof limit, "%g", options_.frameTimeoutSeconds);
            fail(result, std::string("timed out after ") + limit + " s (--timeout)");
        }
    }

    /// How long povray gets to exit on SIGTERM before SIGKILL.
    static constexpr auto kStopGrace = std::chrono::milliseconds(2000);

    static std::vector<ChildProcess*> children(std::vector<RunningFrame>& frames) {
        std::vector<ChildProcess*> all;
        for (RunningFrame& frame : frames)
            all.push_back(&frame.child);
        return all;
    }

    // A frame povray finished is checked (read back) with the injected frame
    // check, whose first call may be costly: OpenImageIO's loads
    // libflypath_images.so, ~0.35 s of CPU (commands/image_module.h), enough
    // to hold back the povray processes of a short run. So the frames povray
    // finished wait, unchecked and under their temporary names, until a core
    // falls idle: every frame has started and fewer povray processes than
    // cores are still rendering (the last ones finish, or shut down). A long
    // run checks them kCheckDelay after its first finished frame instead.
    // Failed attempts need no image check and are handled at once.
    static constexpr auto kCheckDelay = std::chrono::seconds(2);

    bool checksWanted() const {
        const bool coreIdle = queue_.empty() && rendering() < cores_;
        return (coreIdle && !(running_.empty() && unchecked_.empty())) ||
               (!unchecked_.empty() && Clock::now() - unchecked_.front().exited >= kCheckDelay);
    }

    void checkLater(RunningFrame& frame) {
        if (checkStarted_ || !frame.child.status().ok()) {
            finish(frame);
        } else {
            unchecked_.push_back(std::move(frame));
        }
    }

    /// Checks the frames waiting for their first check. A check that throws
    /// (the image library cannot be loaded) ends the run: the waiting
    /// temporaries are removed and the other children stopped.
    void checkWaitingFrames() {
        try {
            for (RunningFrame& frame : unchecked_)
                finish(frame);
        } catch (...) {
            for (RunningFrame& frame : unchecked_)
                OutputLayout::removeFrameTemporaries(frame.temporary);
            unchecked_.clear();
            stopAll();
            throw;
        }
        unchecked_.clear();
        checkStarted_ = true;
    }

    /// The frame's povray has exited: move a whole image into place, or
    /// decide between a second attempt and a failure.
    void finish(RunningFrame& frame) {
        FrameResult& result = report_.frames[frame.job];
        const ExitStatus& status = frame.child.status();
        result.exit = status;
        result.wallSeconds = std::chrono::duration<double>(frame.exited - frame.started).count();
        report_.cpuSeconds += status.cpuSeconds;
        std::error_code ec;
        if (status.ok() && readsBack(frame.temporary)) {
            fs::rename(frame.temporary, result.image, ec);
            OutputLayout::removeFrameTemporaries(frame.temporary);
            if (ec) {
                fail(result,
                     "cannot move the frame into '" + result.image.string() + "': " + ec.message());
                return;
            }
            pending_[result.frame] = {result.hash, status.cpuSeconds};
            result.outcome = FrameOutcome::Rendered;
            progress_.frameDone(result);
            return;
        }
        const std::string why = status.ok() ? "povray exited 0 but '" + frame.temporary.string() +
                                                  "' did not read back as a whole " +
                                                  std::to_string(setup_.width) + "x" +
                                                  std::to_string(setup_.height) + " image"
                                            : "povray " + status.describe();
        // Asked before the temporaries go (they hold the space povray got).
        const std::optional<std::string> full = framesOutOfSpace();
        OutputLayout::removeFrameTemporaries(frame.temporary);
        if (full) {
            // Not the scene's fault, and another attempt would fail the same way.
            failForLackOfSpace(result, why + ": " + *full + " in " + layout_.framesDir().string());
            return;
        }
        const std::string log = library_->withRealFolder(tryReadWholeFile(result.log).value_or(""));
        if (frame.attempt == 1 && !povrayBlamesScene(log)) {
            // Not the scene's fault: a crash by signal, or a failure with no
            // parse error (seen once in CI: exit code 1, nothing in the log).
            // One more try; the failed attempt's log stays beside the new one.
            result.firstAttemptFailure = why;
            result.firstAttemptLog = layout_.firstAttemptLog(result.frame);
            fs::rename(result.log, result.firstAttemptLog, ec);
            if (ec)
                result.firstAttemptLog.clear();
            progress_.frameRetried(result);
            queue_.emplace_front(frame.job, 2);
            return;
        }
        result.errorLines = errorLinesFromLog(log, outDir_);
        const std::string refusal = povrayIoRefusal(log);
        if (!refusal.empty()) {
            fail(result, refusal);
            return;
        }
        if (result.errorLines.empty()) {
            for (const std::string& line : lastLogLines(log))
                result.errorLines.push_back("log ends: " + line);
        }
        fail(result, why + (frame.attempt > 1 ? " (second attempt)" : ""));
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
        fail(result, std::move(why));
    }

    void fail(FrameResult& result, std::string why) {
        result.outcome = FrameOutcome::Failed;
        result.failure = std::move(why);
        progress_.frameDone(result);
        if (options_.failFast)
            stopStarting_ = true;
    }

    /// Stops every povray still running, all at once under one grace period
    /// (16 children that each take a second to exit take a second, not 16).
    void stopAll() {
        stopChildren(children(running_), kStopGrace);
        for (RunningFrame& frame : running_)
            OutputLayout::removeFrameTemporaries(frame.temporary);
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

    /// The end, or an interruption: keep every frame povray has finished
    /// (those that have written their image get a grace period to exit),
    /// stop the others, and leave no partial frame behind.
    void keepFinishedAndStop() {
        std::vector<ChildProcess*> shuttingDown;
        for (RunningFrame& frame : running_) {
            if (frame.imageWritten)
                shuttingDown.push_back(&frame.child);
        }
        waitForChildren(shuttingDown, Clock::now() + kStopGrace);
        takeExited();
        for (RunningFrame& frame : exited_)
            checkLater(frame);
        exited_.clear();
        if (!unchecked_.empty())
            checkWaitingFrames();
        stopAll();
        commitPending(true);
        progress_.end();
    }

    RenderReport report() {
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
    const RenderOptions& options_;
    const RenderSetup& setup_;
    const std::vector<FrameJob>& jobs_;
    const fs::path outDir_;
    const OutputLayout layout_;
    std::ostream& err_;
    const Clock::time_point start_ = Clock::now();
    InterruptSignals signals_;
    RenderProgress progress_;
    const UsableCpus cpus_;
    const int cores_;  ///< CPUs flypath may use (core/usable_cpus.h)
    const int maxJobs_;
    RenderReport report_;
    /// How povray finds the scene's folder; outlives every povray of the run.
    std::optional<PovrayLibrary> library_;
    std::string libraryFailure_;  ///< why library_ could not be made

    std::deque<std::pair<size_t, int>> queue_;  ///< job index, attempt
    bool stopStarting_ = false;
    std::vector<RunningFrame> running_;
    std::vector<RunningFrame> exited_;            ///< povray has exited, not yet handled
    std::vector<RunningFrame> unchecked_;         ///< exited 0, waiting for the first check
    bool checkStarted_ = false;                   ///< the frame check has run: later ones are cheap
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
