#include "render/render_runner.h"

#include <poll.h>
#include <signal.h>
#include <sys/inotify.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <deque>
#include <fstream>
#include <map>
#include <optional>
#include <ostream>
#include <sstream>
#include <system_error>
#include <thread>

#include "core/atomic_file.h"
#include "image/image_module.h"
#include "pov/scene_dependencies.h"
#include "pov/scene_writer.h"
#include "render/content_hash.h"
#include "render/interrupt_signals.h"
#include "render/manifest.h"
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

void createDirectory(const fs::path& dir) {
    std::error_code ec;
    fs::create_directories(dir, ec);
    if (ec) {
        throw Error(ExitCode::IoError,
                    "cannot create output directory '" + dir.string() + "': " + ec.message());
    }
    if (::access(dir.c_str(), W_OK) != 0) {
        throw Error(ExitCode::IoError, "output directory '" + dir.string() + "' is not writable");
    }
}

/// Removes `*.tmp-PID*` files in `dir` left by runs that no longer exist
/// (killed with SIGKILL, or a crash); a live run's temporaries are kept.
void removeStaleTemporaries(const fs::path& dir) {
    std::error_code ec;
    for (const auto& entry : fs::directory_iterator(dir, ec)) {
        const std::string name = entry.path().filename().string();
        const size_t mark = name.find(".tmp-");
        if (mark == std::string::npos)
            continue;
        const long pid = std::strtol(name.c_str() + mark + 5, nullptr, 10);
        if (pid <= 0 || pid == ::getpid())
            continue;
        if (::kill(static_cast<pid_t>(pid), 0) != 0 && errno == ESRCH) {
            fs::remove(entry.path(), ec);
        }
    }
}

std::string readLog(const fs::path& file) {
    std::ifstream in(file, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

/// POV-Ray names files relative to its working directory (OUTDIR): make
/// them usable from where the user is.
std::vector<std::string> errorLinesFromLog(const std::string& log, const fs::path& outDir) {
    std::vector<std::string> lines = povrayErrorLines(log);
    for (std::string& line : lines) {
        const std::string relative = "File 'pov/";
        const size_t at = line.find(relative);
        if (at != std::string::npos) {
            line.replace(at, relative.size(), "File '" + (outDir / "pov").string() + "/");
        }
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

PovrayFrameCommand frameCommand(const RenderSetup& setup, const RenderOptions& options,
                                const FrameJob& job) {
    PovrayFrameCommand command;
    const std::string stem = frameStem(job.frame);
    command.sceneFile = fs::path("pov") / (stem + ".pov");
    command.outputFile = fs::path("frames") / (stem + ".png");
    command.includeDir = fs::absolute(setup.sceneFile).lexically_normal().parent_path();
    command.width = setup.width;
    command.height = setup.height;
    command.time = job.time;
    command.quality = options.quality;
    command.threads = std::max(1, options.threadsPerProcess);
    return command;
}

RenderSetup renderSetup(const CameraPath& path, const RenderOptions& options) {
    if (path.scene.empty()) {
        const std::string file = path.file.empty() ? "the path" : path.file.string();
        throw Error(ExitCode::BadInput,
                    file + " names no scene: add `scene: FILE.pov` to render it");
    }
    RenderSetup setup;
    setup.sceneFile = path.scene;
    setup.width = options.width.value_or(path.width);
    setup.height = options.height.value_or(path.height);
    return setup;
}

std::vector<FrameJob> frameJobs(const CameraPath& path, const std::vector<Pose>& poses,
                                const RenderOptions& options) {
    const RenderSetup setup = renderSetup(path, options);
    const std::string include = setup.sceneFile.filename().string();
    std::map<int, const Pose*> byFrame;
    for (const Pose& pose : poses)
        byFrame[pose.frame] = &pose;

    std::vector<const Pose*> selected;
    if (options.frames.empty()) {
        for (const Pose& pose : poses)
            selected.push_back(&pose);
    } else {
        for (const int frame : options.frames) {
            const auto it = byFrame.find(frame);
            if (it == byFrame.end()) {
                throw Error(ExitCode::BadInput,
                            "frame " + std::to_string(frame) + " is not a frame of the path");
            }
            selected.push_back(it->second);
        }
    }
    std::vector<FrameJob> jobs;
    for (const Pose* pose : selected) {
        jobs.push_back(
            {pose->frame, pose->time, frameSceneText(*pose, include, setup.width, setup.height)});
    }
    return jobs;
}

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
    povray_ = findPovray(options_.povray);

    ContentHash hash;
    hash.addField("flypath-render-1");
    hash.addField(povray_.identity);
    for (const fs::path& file : sceneDependencies(setup_.sceneFile, povrayLibraryPaths())) {
        hash.addField(file.string());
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

/// Reports files closed after writing in one folder (inotify), so that the
/// runner learns when povray has written its image. POV-Ray 3.7 takes about
/// 0.3 s to shut down after that, polling with sleeps; a process in that
/// state no longer counts against -j, so the next frame starts at once
/// instead of leaving the core idle. Without inotify, nothing is reported
/// and slots free only when povray exits.
class ClosedFileWatch {
  public:
    explicit ClosedFileWatch(const fs::path& dir) {
        fd_ = ::inotify_init1(IN_NONBLOCK | IN_CLOEXEC);
        if (fd_ >= 0 && ::inotify_add_watch(fd_, dir.c_str(), IN_CLOSE_WRITE) < 0) {
            ::close(fd_);
            fd_ = -1;
        }
    }
    ~ClosedFileWatch() {
        if (fd_ >= 0)
            ::close(fd_);
    }
    ClosedFileWatch(const ClosedFileWatch&) = delete;
    ClosedFileWatch& operator=(const ClosedFileWatch&) = delete;

    int fd() const { return fd_; }

    /// The names of the files closed since the last call.
    std::vector<std::string> take() {
        std::vector<std::string> names;
        if (fd_ < 0)
            return names;
        alignas(inotify_event) char buffer[4096];
        ssize_t got;
        while ((got = ::read(fd_, buffer, sizeof buffer)) > 0) {
            for (ssize_t at = 0; at < got;) {
                const auto* event = reinterpret_cast<const inotify_event*>(buffer + at);
                if (event->len > 0)
                    names.emplace_back(event->name);
                at += static_cast<ssize_t>(sizeof(inotify_event) + event->len);
            }
        }
        return names;
    }

  private:
    int fd_ = -1;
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
          framesDir_(outDir_ / "frames"),
          err_(err),
          progress_(options_.progress, out, err),
          cores_(std::max(1, static_cast<int>(std::thread::hardware_concurrency()))),
          maxJobs_(options_.jobs > 0 ? options_.jobs : kDefaultProcessesPerCore * cores_) {}

    RenderReport run() {
        for (const fs::path& dir : {outDir_, outDir_ / "pov", framesDir_, outDir_ / "logs"})
            createDirectory(dir);
        for (const fs::path& dir : {outDir_, outDir_ / "pov", framesDir_})
            removeStaleTemporaries(dir);
        plan();
        render();
        return report();
    }

  private:
    // --- Planning -------------------------------------------------------

    void plan() {
        RenderManifest manifest;
        try {
            manifest = RenderManifest::load(manifestFile(outDir_));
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
            report_.frames[i].image = framesDir_ / (frameStem(jobs_[i].frame) + ".png");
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
            writeFileAtomically(outDir_ / "pov" / (frameStem(job.frame) + ".pov"), job.sceneText);

            const ManifestEntry* entry = manifest.find(job.frame);
            if (!options_.force && entry && entry->hash == result.hash &&
                imageModule().imageReadsBack(result.image, setup_.width, setup_.height)) {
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
            commitManifestEntries(outDir_, reusedEntries);
        const int reusedCount = static_cast<int>(
            std::count_if(report_.frames.begin(), report_.frames.end(),
                          [](const FrameResult& r) { return r.outcome == FrameOutcome::Reused; }));
        progress_.begin(static_cast<int>(queue_.size()) + reusedCount, unchanged);
        for (const FrameResult& r : report_.frames) {
            if (r.outcome == FrameOutcome::Reused)
                progress_.frameDone(r);
        }
        stopStarting_ = report_.interrupted;
    }

    /// Links (or copies) the frame from a `reuseFrom` OUTDIR whose manifest
    /// has the same hash and whose image reads back.
    bool reuseFrame(const std::vector<ReuseSource>& sources, const FrameResult& result) const {
        for (const ReuseSource& source : sources) {
            const ManifestEntry* there = source.manifest.find(result.frame);
            const fs::path image = source.outDir / "frames" / (frameStem(result.frame) + ".png");
            if (!there || there->hash != result.hash ||
                !imageModule().imageReadsBack(image, setup_.width, setup_.height)) {
                continue;
            }
            fs::path temporary = result.image;
            temporary += ".tmp-" + std::to_string(::getpid());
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
        closedFiles_.emplace(framesDir_);
        while (!report_.interrupted) {
            startWhileRoom();
            if (!imagesLoaded_ && imagesWanted()) {
                loadImagesAndCheck();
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
        // The last wave: once every frame left has a process, the frames
        // started get a thread per core, so that the last few to finish still
        // keep every core busy. (Threads do not change the pixels, nor the
        // frame's hash.)
        if (static_cast<int>(queue_.size()) < maxJobs_)
            command.threads = std::max(command.threads, cores_);
        const std::string stem = frameStem(job.frame);
        if (attempt == 1) {
            std::error_code ec;  // an earlier run's failed attempt: not this one's
            fs::remove(firstAttemptLog(job.frame), ec);
        }
        command.outputFile =
            fs::path("frames") / (stem + ".tmp-" + std::to_string(::getpid()) + ".png");
        ChildProcess::Spec spec;
        spec.argv.push_back(runner_.povray_.executable.string());
        for (std::string& arg : povrayArguments(command))
            spec.argv.push_back(std::move(arg));
        spec.workingDir = outDir_;
        spec.outputFile = outDir_ / "logs" / (stem + ".log");
        result.log = spec.outputFile;
        result.attempts = attempt;
        try {
            running_.push_back({index, attempt, ChildProcess(spec), outDir_ / command.outputFile,
                                Clock::now(), Clock::time_point{}, false});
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

    void stopTimedOut() {
        if (!hasTimeout())
            return;
        for (size_t i = 0; i < running_.size();) {
            RunningFrame& frame = running_[i];
            if (Clock::now() - frame.started < timeout()) {
                ++i;
                continue;
            }
            frame.child.stop(std::chrono::milliseconds(2000));
            FrameResult& result = report_.frames[frame.job];
            result.exit = frame.child.status();
            result.wallSeconds = secondsSince(frame.started);
            std::error_code ec;
            fs::remove(frame.temporary, ec);
            char limit[32];
            std::snprintf(limit, sizeof limit, "%g", options_.frameTimeoutSeconds);
            fail(result, std::string("timed out after ") + limit + " s (--timeout)");
            running_.erase(running_.begin() + static_cast<long>(i));
        }
    }

    // A frame povray finished is checked (read back) with OpenImageIO,
    // whose loading costs ~0.35 s of CPU (image/image_module.h): enough to
    // hold back the povray processes of a short run. So the frames povray
    // finished wait, unchecked and under their temporary names, until a core
    // falls idle: every frame has started and fewer povray processes than
    // cores are still rendering (the last ones finish, or shut down). A long
    // run loads it kCheckDelay after its first finished frame instead. Failed
    // attempts need no image check and are handled at once.
    static constexpr auto kCheckDelay = std::chrono::seconds(2);

    bool imagesWanted() const {
        const bool coreIdle = queue_.empty() && rendering() < cores_;
        return (coreIdle && !(running_.empty() && unchecked_.empty())) ||
               (!unchecked_.empty() && Clock::now() - unchecked_.front().exited >= kCheckDelay);
    }

    void checkLater(RunningFrame& frame) {
        if (imagesLoaded_ || !frame.child.status().ok()) {
            finish(frame);
        } else {
            unchecked_.push_back(std::move(frame));
        }
    }

    void loadImagesAndCheck() {
        if (!imagesLoaded_) {
            try {
                imageModule();
            } catch (...) {
                for (RunningFrame& frame : unchecked_) {
                    std::error_code ec;
                    fs::remove(frame.temporary, ec);
                }
                stopAll();
                throw;
            }
            imagesLoaded_ = true;
        }
        for (RunningFrame& frame : unchecked_)
            finish(frame);
        unchecked_.clear();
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
        if (status.ok() &&
            imageModule().imageReadsBack(frame.temporary, setup_.width, setup_.height)) {
            fs::rename(frame.temporary, result.image, ec);
            if (ec) {
                fs::remove(frame.temporary, ec);
                fail(result, "cannot move the frame into '" + result.image.string() + "'");
                return;
            }
            pending_[result.frame] = {result.hash, status.cpuSeconds};
            result.outcome = FrameOutcome::Rendered;
            progress_.frameDone(result);
            return;
        }
        fs::remove(frame.temporary, ec);
        const std::string log = readLog(result.log);
        const std::string why = status.ok() ? "povray exited 0 but '" + frame.temporary.string() +
                                                  "' did not read back as a whole " +
                                                  std::to_string(setup_.width) + "x" +
                                                  std::to_string(setup_.height) + " image"
                                            : "povray " + status.describe();
        if (frame.attempt == 1 && !povrayBlamesScene(log)) {
            // Not the scene's fault: a crash by signal, or a failure with no
            // parse error (seen once in CI: exit code 1, nothing in the log).
            // One more try; the failed attempt's log stays beside the new one.
            result.firstAttemptFailure = why;
            result.firstAttemptLog = firstAttemptLog(result.frame);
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

    /// Where the log of a failed first attempt is kept when povray runs again.
    fs::path firstAttemptLog(int frame) const {
        return outDir_ / "logs" / (frameStem(frame) + ".attempt1.log");
    }

    void fail(FrameResult& result, std::string why) {
        result.outcome = FrameOutcome::Failed;
        result.failure = std::move(why);
        progress_.frameDone(result);
        if (options_.failFast)
            stopStarting_ = true;
    }

    void stopAll() {
        for (RunningFrame& frame : running_) {
            frame.child.stop(std::chrono::milliseconds(2000));
            std::error_code ec;
            fs::remove(frame.temporary, ec);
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
        commitManifestEntries(outDir_, pending_);
        pending_.clear();
        lastCommit_ = Clock::now();
    }

    /// The end, or an interruption: keep every frame povray has finished
    /// (those that have written their image get a grace period to exit),
    /// stop the others, and leave no partial frame behind.
    void keepFinishedAndStop() {
        const auto grace = Clock::now() + std::chrono::seconds(2);
        for (RunningFrame& frame : running_) {
            while (frame.imageWritten && !frame.child.tryWait() && Clock::now() < grace)
                std::this_thread::sleep_for(std::chrono::milliseconds(5));
        }
        takeExited();
        for (RunningFrame& frame : exited_)
            checkLater(frame);
        exited_.clear();
        if (!unchecked_.empty())
            loadImagesAndCheck();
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
    const fs::path framesDir_;
    std::ostream& err_;
    const Clock::time_point start_ = Clock::now();
    InterruptSignals signals_;
    RenderProgress progress_;
    const int cores_;
    const int maxJobs_;
    RenderReport report_;

    std::deque<std::pair<size_t, int>> queue_;  ///< job index, attempt
    bool stopStarting_ = false;
    std::vector<RunningFrame> running_;
    std::vector<RunningFrame> exited_;     ///< povray has exited, not yet handled
    std::vector<RunningFrame> unchecked_;  ///< exited 0, waiting for OpenImageIO
    bool imagesLoaded_ = false;
    std::optional<ClosedFileWatch> closedFiles_;  ///< from render(): frames/ must exist
    std::map<int, ManifestEntry> pending_;        ///< finished, not yet in the manifest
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
