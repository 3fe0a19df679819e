// Timeouts, stopping processes, and the end of a run (runner_session_pvt.h).
#include <algorithm>

#include "core/messages.h"
#include "core/number_format.h"
#include "render/runner_session_pvt.h"

namespace flypath {

using runner_detail::kStopGrace;
using runner_detail::secondsSince;

namespace {

std::vector<ChildProcess*> children(std::vector<runner_detail::RunningChunk>& chunks) {
    std::vector<ChildProcess*> all;
    for (runner_detail::RunningChunk& chunk : chunks)
        all.push_back(&chunk.child);
    return all;
}

}  // namespace

RenderRunner::Session::Clock::duration RenderRunner::Session::timeout() const {
    return std::chrono::duration_cast<Clock::duration>(
        std::chrono::duration<double>(options_.frameTimeoutSeconds));
}

void RenderRunner::Session::stopTimedOut() {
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
        removeImages(chunk);
        failFirstRequeueRest(
            chunk.jobs, chunk.done,
            "timed out after " + shortNumber(options_.frameTimeoutSeconds, 6) + " s (--timeout)");
    }
}

void RenderRunner::Session::stopAll() {
    stopChildren(children(running_), kStopGrace);
    for (RunningChunk& chunk : running_) {
        report_.cpuSeconds += chunk.child.status().cpuSeconds;
        removeImages(chunk);
    }
    running_.clear();
}

void RenderRunner::Session::keepFinishedAndStop() {
    acceptClosedImages();
    std::vector<ChildProcess*> shuttingDown;
    for (RunningChunk& chunk : running_) {
        if (chunk.allWritten())
            shuttingDown.push_back(&chunk.child);
    }
    waitForChildren(shuttingDown, Clock::now() + kStopGrace);
    if (!report_.interrupted)
        handleExited(ExitedChunks::All);
    const bool stoppedSome = !running_.empty();
    stopAll();
    // Each frame's temporaries are removed as it is accepted or fails; the sweep (a
    // listing of frames/: a million names at a million frames, issue 22) is for
    // anything a renderer wrote under another name when a run did not end whole.
    // A temporary it could miss is removed by the next run (removeStaleTemporaries).
    const bool whole =
        !stoppedSome && !report_.interrupted && !outOfSpace_ &&
        std::all_of(report_.frames.begin(), report_.frames.end(), [](const FrameResult& r) {
            return r.outcome == FrameOutcome::Rendered || r.outcome == FrameOutcome::Skipped ||
                   r.outcome == FrameOutcome::Reused;
        });
    if (!whole)
        layout_.removeOwnTemporaries();
    commitPending(ManifestFlush::Now);
    progress_.end();
}

void RenderRunner::Session::commitPending(ManifestFlush when) {
    try {
        manifest_.flush(when);
    } catch (const Error& e) {
        // The frames are in place; only their entries wait (tried again
        // each second; lost, they only cost a re-render).
        if (!manifestWarned_)
            warn(err_) << e.what() << "; finished frames are kept\n";
        manifestWarned_ = true;
        if (framesOutOfSpace())
            stopForLackOfSpace();
    }
}

}  // namespace flypath
