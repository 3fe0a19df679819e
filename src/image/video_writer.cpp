#include "image/video_writer.h"

#include <cstring>
#include <fstream>
#include <system_error>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/number_format.h"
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

// How long ffmpeg gets to exit on SIGTERM before SIGKILL when a writer is
// abandoned.
constexpr std::chrono::milliseconds kStopGrace(2000);

/// The end of ffmpeg's messages: the lines that say what went wrong.
std::string lastMessages(std::string text) {
    while (!text.empty() && (text.back() == '\n' || text.back() == '\r'))
        text.pop_back();
    if (text.size() > 2000)
        text = "..." + text.substr(text.size() - 2000);
    return text;
}

}  // namespace

ExitStatus runFfmpeg(const std::vector<std::string>& argv, const std::function<bool()>& interrupted,
                     std::string& messages, const std::function<void()>& cleanUp,
                     const fs::path& workingDir) {
    ChildProcess::Spec spec;
    spec.argv = argv;
    spec.workingDir = workingDir;
    spec.captureStderr = true;
    ChildProcess child(spec);
    while (!waitForChildren({&child},
                            std::chrono::steady_clock::now() + std::chrono::milliseconds(100))) {
        if (interrupted && interrupted()) {
            child.stop(kStopGrace);
            cleanUp();
            throw Error(ExitCode::Interrupted, "interrupted while ffmpeg was writing");
        }
    }
    messages = lastMessages(child.capturedStderr());
    return child.status();
}

bool mp4IsComplete(const fs::path& file) {
    std::error_code ec;
    if (!fs::is_regular_file(file, ec))  // a FIFO in its place would block the open below
        return false;
    std::ifstream in(file, std::ios::binary);
    const auto size = fs::file_size(file, ec);
    if (!in || ec)
        return false;
    unsigned long long at = 0;
    bool ftyp = false, moov = false, mdat = false, moovFirst = false;
    while (at < size) {
        unsigned char header[16];
        in.seekg(static_cast<std::streamoff>(at));
        if (!in.read(reinterpret_cast<char*>(header), 8))
            return false;
        unsigned long long length = 0;
        for (int i = 0; i < 4; ++i)
            length = length << 8 | header[i];
        const std::string type(reinterpret_cast<const char*>(header + 4), 4);
        if (length == 1) {  // a 64-bit size follows the type
            if (!in.read(reinterpret_cast<char*>(header + 8), 8))
                return false;
            length = 0;
            for (int i = 8; i < 16; ++i)
                length = length << 8 | header[i];
        } else if (length == 0) {  // to the end of the file
            length = size - at;
        }
        if (length < 8 || length > size - at)
            return false;
        ftyp = ftyp || type == "ftyp";
        if (type == "moov") {
            moov = true;
            moovFirst = !mdat;
        }
        mdat = mdat || type == "mdat";
        at += length;
    }
    return ftyp && moov && mdat && moovFirst;
}

VideoWriter::VideoWriter(fs::path file, int width, int height, double fps, int crf)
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
                 shortNumber(fps, 12),
                 "-i",
                 "-",
                 "-c:v",
                 "libx264",
                 "-crf",
                 std::to_string(crf),
                 "-vf",
                 "scale=out_color_matrix=bt709:out_range=tv",
                 "-pix_fmt",
                 "yuv420p",
                 "-colorspace",
                 "bt709",
                 "-color_primaries",
                 "bt709",
                 "-color_trc",
                 "bt709",
                 "-color_range",
                 "tv",
                 "-movflags",
                 "+faststart",
                 "-f",
                 "mp4",
                 temporary_.string()};
    spec.pipeInput = true;
    spec.captureStderr = true;
    // Its own process group: a Ctrl-C reaches flypath alone, which stops
    // ffmpeg and removes the temporary (flypath assemble exits 130).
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
    const std::string text = lastMessages(child_->capturedStderr());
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

void VideoWriter::finish(const std::function<bool()>& interrupted) {
    if (!child_)
        throw Error(ExitCode::IoError, "MP4 " + file_.string() + " is already finished");
    child_->closeInput();  // end of input: ffmpeg flushes and exits
    while (!waitForChildren({&*child_},
                            std::chrono::steady_clock::now() + std::chrono::milliseconds(100))) {
        if (interrupted && interrupted()) {
            stopChild();
            throw Error(ExitCode::Interrupted, "interrupted while ffmpeg was writing");
        }
    }
    const bool ok = child_->status().ok();
    const std::string failure = childFailure();
    child_.reset();
    std::error_code ec;
    if (!ok || frames_ == 0) {
        fs::remove(temporary_, ec);
        throw Error(ExitCode::IoError, "ffmpeg failed to write " + file_.string() + failure);
    }
    try {
        syncFile(temporary_);
    } catch (const Error& e) {
        fs::remove(temporary_, ec);
        throw Error(ExitCode::IoError, std::string(e.what()) + " (ffmpeg's MP4)");
    }
    if (!mp4IsComplete(temporary_)) {
        fs::remove(temporary_, ec);
        throw Error(ExitCode::IoError, "ffmpeg's MP4 for " + file_.string() +
                                           " is not complete (a full disk?); the old file is kept");
    }
    fs::rename(temporary_, file_, ec);
    if (ec) {
        std::error_code ignored;
        fs::remove(temporary_, ignored);
        throw Error(ExitCode::IoError, "cannot write " + file_.string() + ": " + ec.message());
    }
}

}  // namespace flypath
