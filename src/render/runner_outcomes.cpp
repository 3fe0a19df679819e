// What becomes of each frame: accepted as its image closes, failed, or tried
// once more; and what a process's exit means for its chunk
// (runner_session_pvt.h).
#include <algorithm>
#include <system_error>

#include "core/atomic_file.h"
#include "core/disk_space.h"
#include "render/runner_session_pvt.h"

namespace flypath {

namespace fs = std::filesystem;
using runner_detail::secondsSince;

void RenderRunner::Session::acceptClosedImages() {
    for (const std::string& name : closedFiles_->take()) {
        noteClosedSubframe(name);
        for (RunningChunk& chunk : running_) {
            for (size_t k = chunk.done; k < chunk.images.size(); ++k) {
                if (chunk.images[k].filename() == name)
                    chunk.closed[k] = true;
            }
        }
    }
    for (RunningChunk& chunk : running_) {
        averageFinishedSubframes(chunk, false);
        while (!chunk.allWritten() && chunk.closed[chunk.done] && acceptFrame(chunk))
            ;
    }
}

bool RenderRunner::Session::acceptFrame(RunningChunk& chunk) {
    const size_t k = chunk.done;
    FrameResult& result = report_.frames[chunk.jobs[k]];
    // Stamped before the check: the stamp recorded is of the bytes checked, or none.
    const std::optional<FileStamp> checked = fileStamp(chunk.images[k]);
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
             Blame::NotTheScene);
        return true;
    }
    manifest_.add(result.frame,
                  {hashOf(chunk.jobs[k]), frameCpu, acceptedStamp(checked, result.image)});
    measuredCpuTotal_ += frameCpu;
    ++measuredFrames_;
    result.outcome = FrameOutcome::Rendered;
    failurePolicy_.frameSucceeded();
    progress_.frameDone(result);
    return true;
}

void RenderRunner::Session::handleExited(ExitedChunks which) {
    for (size_t i = 0; i < running_.size();) {
        if ((which == ExitedChunks::Reported && !running_[i].exitReported) ||
            !running_[i].child.tryWait()) {
            ++i;
            continue;
        }
        RunningChunk chunk = std::move(running_[i]);
        running_.erase(running_.begin() + static_cast<long>(i));
        chunk.exited = Clock::now();
        finishChunk(chunk);
    }
}

void RenderRunner::Session::finishChunk(RunningChunk& chunk) {
    const ExitStatus& status = chunk.child.status();
    report_.cpuSeconds += status.cpuSeconds;
    averageFinishedSubframes(chunk, true);
    while (!chunk.allWritten() && fs::exists(chunk.images[chunk.done]) && acceptFrame(chunk))
        ;
    if (chunk.allWritten())
        return;
    const size_t failed = chunk.done;
    FrameResult& result = report_.frames[chunk.jobs[failed]];
    result.exit = status;
    result.wallSeconds = std::chrono::duration<double>(chunk.exited - chunk.frameStarted).count();
    const std::string why =
        status.ok() ? backend_.name() + " exited 0 but '" + chunk.images[failed].string() +
                          "' did not read back as a whole " + std::to_string(setup_.width) + "x" +
                          std::to_string(setup_.height) + " image"
                    : backend_.name() + " " + status.describe();
    // Asked before the temporaries go (they hold the space the renderer got).
    const std::optional<std::string> full = framesOutOfSpace();
    requeue(chunk.jobs, failed + 1);
    removeImages(chunk);
    if (full) {
        // Not the scene's fault, and another attempt would fail the same way.
        stopForLackOfSpace();
        fail(result, why + ": " + *full + " in " + layout_.framesDir().string(),
             Blame::NotTheScene);
        return;
    }
    failOrRetry(chunk, failed, why);
}

void RenderRunner::Session::failOrRetry(RunningChunk& chunk, size_t k, const std::string& why) {
    FrameResult& result = report_.frames[chunk.jobs[k]];
    const std::string log = backendRun_->userFacingLog(tryReadWholeFile(result.log).value_or(""));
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
        queue_.push_front({chunk.jobs[k], 2});
        return;
    }
    const Blame blame = diagnosis.blamesScene ? Blame::Scene : Blame::NotTheScene;
    result.errorLines = diagnosis.errorLines;
    if (!diagnosis.refusal.empty()) {
        fail(result, diagnosis.refusal, Blame::Scene);
        return;
    }
    if (result.errorLines.empty()) {
        for (const std::string& line : lastLogLines(log))
            result.errorLines.push_back("log ends: " + line);
    }
    fail(result, why + (chunk.attempt > 1 ? " (second attempt)" : ""), blame);
}

void RenderRunner::Session::failFirstRequeueRest(const std::vector<size_t>& jobs, size_t from,
                                                 std::string why) {
    requeue(jobs, from + 1);
    fail(report_.frames[jobs[from]], std::move(why), Blame::NotTheScene);
}

void RenderRunner::Session::requeue(const std::vector<size_t>& jobs, size_t from) {
    for (size_t k = jobs.size(); k-- > from;)
        queue_.push_front({jobs[k], 1});
}

void RenderRunner::Session::removeImages(const RunningChunk& chunk) {
    for (size_t k = chunk.done; k < chunk.images.size(); ++k) {
        OutputLayout::removeFrameTemporaries(chunk.images[k]);
        if (!chunk.subframes.empty()) {  // motion blur: never outlive their frame
            for (const fs::path& sub : chunk.subframes[k])
                OutputLayout::removeFrameTemporaries(sub);
        }
    }
}

std::optional<std::string> RenderRunner::Session::framesOutOfSpace() const {
    const std::uintmax_t frameBytes =
        3ull * static_cast<std::uintmax_t>(setup_.width) * setup_.height +
        runner_detail::kFrameSpaceSlackBytes;
    return outOfSpaceReason(layout_.framesDir(),
                            std::min(frameBytes, runner_detail::kFrameSpaceCapBytes));
}

void RenderRunner::Session::stopForLackOfSpace() {
    outOfSpace_ = stopStarting_ = true;
}

void RenderRunner::Session::fail(FrameResult& result, std::string why, Blame blame) {
    result.outcome = FrameOutcome::Failed;
    result.failure = std::move(why);
    const FailureVerdict verdict =
        failurePolicy_.frameFailed(result.frame, blame == Blame::Scene, result.errorLines);
    result.sameErrorAsFrame = verdict.sameAsFrame;
    progress_.frameDone(result);
    if (verdict.stopRun) {
        err_ << failurePolicyStopMessage(failurePolicy_) << '\n';
        stopStarting_ = true;
    }
    if (options_.failFast)
        stopStarting_ = true;
}

}  // namespace flypath
