// One call of RenderRunner::run: plan, the poll loop, the report
// (runner_session_pvt.h).
#include <poll.h>

#include <algorithm>
#include <cerrno>

#include "core/messages.h"
#include "render/runner_session_pvt.h"

namespace flypath {

namespace fs = std::filesystem;
using runner_detail::secondsSince;

RenderRunner::Session::Session(const RenderRunner& runner, const std::vector<FrameJob>& jobs,
                               fs::path outDir, std::ostream& out, std::ostream& err)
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

RenderReport RenderRunner::Session::run() {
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
        say(err_) << layout_.root().string()
                  << " is out of space: no more frames were started; free some and run the same "
                     "command to resume\n";
    }
    return report();
}

void RenderRunner::Session::render() {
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
        handleExited(ExitedChunks::Reported);
        stopTimedOut();
        noteCoresFallingIdle();
        // --fail-fast, or a scene that fails every frame: frames still
        // rendering are stopped, not awaited.
        if (stopStarting_ && (options_.failFast || failurePolicy_.stopped()))
            stopAll();
        commitPending(ManifestFlush::IfDue);
        progress_.tick();
    }
    keepFinishedAndStop();
}

// Nothing left to start and no more processes rendering than cores (POV-Ray's
// polling leaves a core half idle under one process).
void RenderRunner::Session::noteCoresFallingIdle() {
    if (coresFallingIdle_ || !options_.whenCoresFallIdle || !queue_.empty() || rendering() > cores_)
        return;
    coresFallingIdle_ = true;
    options_.whenCoresFallIdle();
}

void RenderRunner::Session::waitForEvents() {
    std::vector<pollfd> fds;
    fds.push_back({signals_.fd(), POLLIN, 0});
    if (closedFiles_->fd() >= 0)
        fds.push_back({closedFiles_->fd(), POLLIN, 0});
    // Without inotify, frames are accepted when their process exits
    // (finishChunk); only a kernel without pidfds needs polling.
    bool pollable = true;
    Clock::time_point wakeUp =
        Clock::now() + (options_.progress == ProgressStyle::Bar ? runner_detail::kBarRedrawInterval
                                                                : runner_detail::kIdleWakeInterval);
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
        wakeUp = std::min(wakeUp, Clock::now() + runner_detail::kExitPollInterval);
    const auto wait = std::chrono::duration_cast<std::chrono::milliseconds>(wakeUp - Clock::now());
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

RenderReport RenderRunner::Session::report() {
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

}  // namespace flypath
