#include "image/video_writer.h"

#include <cstring>
#include <sstream>
#include <system_error>

#include "core/error.h"
#include "image/frame_sequence.h"

namespace flypath {

namespace fs = std::filesystem;

std::optional<fs::path> findFfmpeg() {
    return findOnPath("ffmpeg");
}

std::string ffmpegMissingMessage() {
    return "ffmpeg was not found on PATH, so no MP4 was written; install it with "
           "`sudo apt-get install ffmpeg` (Debian/Ubuntu)";
}

namespace {

std::string describeStatus(const ExitStatus& status) {
    if (status.signaled)
        return "was killed by signal " + std::to_string(status.signal);
    return "exited with code " + std::to_string(status.code);
}

std::string formatRate(double fps) {
    std::ostringstream text;
    text.precision(12);
    text << fps;
    return text.str();
}

// How long ffmpeg gets to exit on SIGTERM before SIGKILL when a writer is
// abandoned.
constexpr std::chrono::milliseconds kStopGrace(2000);

}  // namespace

VideoWriter::VideoWriter(fs::path file, int width, int height, double fps)
    : file_(std::move(file)),
      temporary_(temporarySibling(file_)),
      width_(width),
      height_(height),
      encodedWidth_(width + (width % 2)),
      encodedHeight_(height + (height % 2)) {
    if (width < 1 || height < 1)
        throw Error(ExitCode::BadInput, "video frames must not be empty");
    if (!(fps > 0.0))
        throw Error(ExitCode::BadInput, "fps must be positive");
    const std::optional<fs::path> ffmpeg = findFfmpeg();
    if (!ffmpeg)
        throw Error(ExitCode::ToolMissing, ffmpegMissingMessage());

    const std::string size = std::to_string(encodedWidth_) + "x" + std::to_string(encodedHeight_);
    ChildProcess::Spec spec;
    spec.argv = {ffmpeg->string(),
                 "-hide_banner",
                 "-loglevel",
                 "error",
                 "-y",
                 "-f",
                 "rawvideo",
                 "-pix_fmt",
                 "rgb24",
                 "-s",
                 size,
                 "-r",
                 formatRate(fps),
                 "-i",
                 "-",
                 "-c:v",
                 "libx264",
                 "-pix_fmt",
                 "yuv420p",
                 "-f",
                 "mp4",
                 temporary_.string()};
    spec.pipeInput = true;
    spec.captureStderr = true;
    spec.ownProcessGroup = false;
    try {
        child_.emplace(spec);
    } catch (const Error& e) {
        // Found but not startable: as good as missing.
        throw Error(ExitCode::ToolMissing, e.what());
    }
    row_.resize(static_cast<std::size_t>(encodedWidth_) * encodedHeight_ * 3);
}

VideoWriter::~VideoWriter() {
    stopChild();
}

void VideoWriter::stopChild() {
    if (!child_)
        return;
    child_->closeInput();
    child_->stop(kStopGrace);
    child_.reset();
    std::error_code ignored;
    fs::remove(temporary_, ignored);
}

std::string VideoWriter::childFailure() {
    std::string text = child_->capturedStderr();
    // The last few lines are the ones that say what went wrong.
    while (!text.empty() && (text.back() == '\n' || text.back() == '\r'))
        text.pop_back();
    if (text.size() > 2000)
        text = "..." + text.substr(text.size() - 2000);
    return " (it " + describeStatus(child_->status()) + ")" + (text.empty() ? "" : ":\n" + text);
}

void VideoWriter::append(const OIIO::ImageBuf& frame) {
    if (!child_)
        throw Error(ExitCode::IoError, "MP4 " + file_.string() + " is finished");
    const OIIO::ImageSpec& in = frame.spec();
    if (in.width != width_ || in.height != height_ || in.nchannels != 3) {
        throw Error(ExitCode::BadInput,
                    "video frame " + std::to_string(frames_) + " is " + std::to_string(in.width) +
                        "x" + std::to_string(in.height) + ", expected " + std::to_string(width_) +
                        "x" + std::to_string(height_) + " RGB");
    }
    // Pixels into the padded buffer: each row at the encoded stride, then the
    // last column and row repeated where the size was odd.
    const std::size_t stride = static_cast<std::size_t>(encodedWidth_) * 3;
    frame.get_pixels(OIIO::ROI(0, width_, 0, height_, 0, 1, 0, 3), OIIO::TypeDesc::UINT8,
                     row_.data(), 3, static_cast<OIIO::stride_t>(stride));
    if (encodedWidth_ != width_) {
        for (int y = 0; y < height_; ++y) {
            unsigned char* r = row_.data() + y * stride;
            std::memcpy(r + width_ * 3, r + (width_ - 1) * 3, 3);
        }
    }
    if (encodedHeight_ != height_) {
        std::memcpy(row_.data() + height_ * stride, row_.data() + (height_ - 1) * stride, stride);
    }

    if (!child_->writeInput(row_.data(), row_.size())) {
        // ffmpeg closed its input: it failed; say how.
        child_->closeInput();
        child_->wait();
        const std::string failure = childFailure();
        child_.reset();
        std::error_code ignored;
        fs::remove(temporary_, ignored);
        throw Error(ExitCode::IoError,
                    "ffmpeg stopped reading frames for " + file_.string() + failure);
    }
    ++frames_;
}

void VideoWriter::finish() {
    if (!child_)
        throw Error(ExitCode::IoError, "MP4 " + file_.string() + " is already finished");
    child_->closeInput();  // end of input: ffmpeg flushes and exits
    child_->wait();
    const bool ok = child_->status().ok();
    const std::string failure = childFailure();
    child_.reset();
    std::error_code ec;
    if (!ok || frames_ == 0) {
        fs::remove(temporary_, ec);
        throw Error(ExitCode::IoError, "ffmpeg failed to write " + file_.string() + failure);
    }
    fs::rename(temporary_, file_, ec);
    if (ec) {
        std::error_code ignored;
        fs::remove(temporary_, ignored);
        throw Error(ExitCode::IoError, "cannot write " + file_.string() + ": " + ec.message());
    }
}

}  // namespace flypath
