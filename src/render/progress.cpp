#include "render/progress.h"

#include <ostream>

#include "core/messages.h"
#include "core/number_format.h"
#include "pov/scene_writer.h"

namespace flypath {

RenderProgress::RenderProgress(ProgressStyle style, std::ostream& out, std::ostream& err)
    : style_(style), out_(out), err_(err) {}

std::string describeFailure(const FrameResult& r) {
    std::string text = messageLine(MessageKind::Plain,
                                   "frame " + std::to_string(r.frame) + " failed: " + r.failure);
    if (r.sameErrorAsFrame >= 0) {
        // One block per distinct error: a broken scene fails every frame alike.
        return text + " (log: " + r.log.string() + "), the same error as frame " +
               std::to_string(r.sameErrorAsFrame) + "\n";
    }
    if (!r.log.empty())
        text += " (log: " + r.log.string() + ")";
    text += "\n";
    for (const std::string& line : r.errorLines)
        text += "  " + line + "\n";
    return text;
}

void RenderProgress::begin(int toRun, int unchanged) {
    total_ = toRun;
    done_ = 0;
    start_ = std::chrono::steady_clock::now();
    if (style_ == ProgressStyle::Quiet)
        return;
    if (unchanged > 0) {
        out_ << unchanged << (unchanged == 1 ? " frame" : " frames")
             << " unchanged since the last render, skipped\n";
    }
    if (style_ == ProgressStyle::Bar)
        drawBar(true);
    out_.flush();
}

void RenderProgress::frameDone(const FrameResult& r) {
    ++done_;
    if (r.outcome == FrameOutcome::Failed) {
        clearBar();
        out_.flush();
        err_ << describeFailure(r);
        err_.flush();
    }
    if (style_ == ProgressStyle::Lines) {
        // The frame's file name (FrameNaming), as the user finds it in frames/.
        out_ << (r.image.empty() ? frameStem(r.frame) : r.image.stem().string()) << ' ';
        switch (r.outcome) {
            case FrameOutcome::Rendered:
                out_ << "rendered in " << fixedNumber(r.wallSeconds, 2) << " s";
                break;
            case FrameOutcome::Reused:
                out_ << "reused (identical frame in another output)";
                break;
            default:
                out_ << "failed";
                break;
        }
        out_ << " [" << done_ << '/' << total_ << "]\n";
        out_.flush();
    } else if (style_ == ProgressStyle::Bar) {
        drawBar(true);
    }
}

void RenderProgress::frameRetried(const FrameResult& r) {
    if (style_ == ProgressStyle::Quiet)
        return;
    clearBar();
    out_.flush();
    say(err_) << "frame " << r.frame << ": " << r.firstAttemptFailure
              << " with no error in the scene; rendering it once more";
    if (!r.firstAttemptLog.empty())
        err_ << " (log of that attempt: " << r.firstAttemptLog.string() << ")";
    err_ << "\n";
    err_.flush();
}

void RenderProgress::tick() {
    if (style_ == ProgressStyle::Bar)
        drawBar(false);
}

void RenderProgress::end() {
    if (style_ == ProgressStyle::Bar && barShown_) {
        out_ << '\n';
        out_.flush();
        barShown_ = false;
    }
}

void RenderProgress::clearBar() {
    if (barShown_)
        out_ << "\r\033[K";
    barShown_ = false;
}

void RenderProgress::drawBar(bool force) {
    const auto now = std::chrono::steady_clock::now();
    if (!force && now - lastDraw_ < std::chrono::milliseconds(250))
        return;
    lastDraw_ = now;
    const double elapsed = std::chrono::duration<double>(now - start_).count();
    // Frames per second of rendering, written "frames/s": "fps" would read as
    // the path's frame rate.
    const double fps = elapsed > 0.0 ? done_ / elapsed : 0.0;
    constexpr int kWidth = 30;
    const int filled = total_ > 0 ? done_ * kWidth / total_ : kWidth;
    std::string bar(static_cast<size_t>(filled), '#');
    bar.resize(kWidth, '-');
    std::string text = "\r[" + bar + "] " + std::to_string(done_) + "/" + std::to_string(total_) +
                       " frames  " + fixedNumber(fps, 2) + " frames/s";
    if (fps > 0.0 && done_ < total_)
        text += "  ETA " + fixedNumber((total_ - done_) / fps, 0) + " s";
    out_ << text << "\033[K";
    out_.flush();
    barShown_ = true;
}

}  // namespace flypath
