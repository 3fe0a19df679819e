#include "image/video_writer.h"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <sstream>
#include <system_error>

#include "core/error.h"
#include "image/frame_sequence.h"

extern char** environ;

namespace flypath {

namespace fs = std::filesystem;

std::optional<fs::path> findExecutable(const std::string& name, const std::string& searchPath) {
    std::size_t begin = 0;
    while (begin <= searchPath.size()) {
        std::size_t end = searchPath.find(':', begin);
        if (end == std::string::npos)
            end = searchPath.size();
        const std::string dir = searchPath.substr(begin, end - begin);
        const fs::path candidate = (dir.empty() ? fs::path(".") : fs::path(dir)) / name;
        struct stat info {};
        if (::stat(candidate.c_str(), &info) == 0 && S_ISREG(info.st_mode) &&
            ::access(candidate.c_str(), X_OK) == 0) {
            return candidate;
        }
        begin = end + 1;
    }
    return std::nullopt;
}

std::optional<fs::path> findFfmpeg() {
    const char* path = std::getenv("PATH");
    return findExecutable("ffmpeg", path ? path : "");
}

std::string ffmpegMissingMessage() {
    return "ffmpeg was not found on PATH, so no MP4 was written; install it with "
           "`sudo apt-get install ffmpeg` (Debian/Ubuntu)";
}

namespace {

std::string describeStatus(int status) {
    if (WIFEXITED(status))
        return "exited with code " + std::to_string(WEXITSTATUS(status));
    if (WIFSIGNALED(status))
        return "was killed by signal " + std::to_string(WTERMSIG(status));
    return "ended with status " + std::to_string(status);
}

int waitForChild(pid_t child) {
    int status = 0;
    while (::waitpid(child, &status, 0) < 0) {
        if (errno != EINTR)
            return -1;
    }
    return status;
}

std::string formatRate(double fps) {
    std::ostringstream text;
    text.precision(12);
    text << fps;
    return text.str();
}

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

    log_ = std::tmpfile();
    if (!log_)
        throw Error(ExitCode::IoError, "cannot create a temporary file for ffmpeg's log");
    ::fcntl(fileno(log_), F_SETFD, FD_CLOEXEC);

    int ends[2];
    if (::socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, ends) != 0) {
        std::fclose(log_);
        log_ = nullptr;
        throw Error(ExitCode::IoError,
                    std::string("cannot create a pipe for ffmpeg: ") + std::strerror(errno));
    }
    socket_ = ends[0];

    const std::string size = std::to_string(encodedWidth_) + "x" + std::to_string(encodedHeight_);
    const std::string rate = formatRate(fps);
    std::vector<std::string> args = {ffmpeg->string(),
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
                                     rate,
                                     "-i",
                                     "-",
                                     "-c:v",
                                     "libx264",
                                     "-pix_fmt",
                                     "yuv420p",
                                     "-f",
                                     "mp4",
                                     temporary_.string()};
    std::vector<char*> argv;
    for (auto& a : args)
        argv.push_back(a.data());
    argv.push_back(nullptr);

    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_adddup2(&actions, ends[1], STDIN_FILENO);
    posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
    posix_spawn_file_actions_adddup2(&actions, fileno(log_), STDERR_FILENO);
    posix_spawnattr_t attributes;
    posix_spawnattr_init(&attributes);
    sigset_t none, defaults;
    sigemptyset(&none);
    sigemptyset(&defaults);
    sigaddset(&defaults, SIGPIPE);
    sigaddset(&defaults, SIGINT);
    sigaddset(&defaults, SIGTERM);
    posix_spawnattr_setsigmask(&attributes, &none);
    posix_spawnattr_setsigdefault(&attributes, &defaults);
    posix_spawnattr_setflags(&attributes, POSIX_SPAWN_SETSIGMASK | POSIX_SPAWN_SETSIGDEF);
    const int spawned =
        ::posix_spawn(&child_, argv[0], &actions, &attributes, argv.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    posix_spawnattr_destroy(&attributes);
    ::close(ends[1]);
    if (spawned != 0) {
        child_ = -1;
        stopChild();
        throw Error(ExitCode::ToolMissing,
                    "cannot start " + ffmpeg->string() + ": " + std::strerror(spawned));
    }
    row_.resize(static_cast<std::size_t>(encodedWidth_) * encodedHeight_ * 3);
}

VideoWriter::~VideoWriter() {
    stopChild();
}

void VideoWriter::stopChild() {
    if (socket_ >= 0) {
        ::close(socket_);
        socket_ = -1;
    }
    if (child_ > 0) {
        ::kill(child_, SIGTERM);
        waitForChild(child_);
        child_ = -1;
        std::error_code ignored;
        fs::remove(temporary_, ignored);
    }
    if (log_) {
        std::fclose(log_);
        log_ = nullptr;
    }
}

std::string VideoWriter::childMessages() const {
    if (!log_)
        return {};
    std::fflush(log_);
    std::rewind(log_);
    std::string text;
    char buffer[4096];
    std::size_t n;
    while ((n = std::fread(buffer, 1, sizeof buffer, log_)) > 0)
        text.append(buffer, n);
    // The last few lines are the ones that say what went wrong.
    while (!text.empty() && (text.back() == '\n' || text.back() == '\r'))
        text.pop_back();
    if (text.size() > 2000)
        text = "..." + text.substr(text.size() - 2000);
    return text;
}

void VideoWriter::append(const OIIO::ImageBuf& frame) {
    if (socket_ < 0)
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

    std::size_t sent = 0;
    while (sent < row_.size()) {
        const ssize_t n = ::send(socket_, row_.data() + sent, row_.size() - sent, MSG_NOSIGNAL);
        if (n < 0 && errno == EINTR)
            continue;
        if (n <= 0) {
            // ffmpeg closed its input: it failed; say how.
            ::close(socket_);
            socket_ = -1;
            const int status = waitForChild(child_);
            child_ = -1;
            const std::string messages = childMessages();
            std::error_code ignored;
            fs::remove(temporary_, ignored);
            throw Error(ExitCode::IoError, "ffmpeg stopped reading frames for " + file_.string() +
                                               " (it " + describeStatus(status) + ")" +
                                               (messages.empty() ? "" : ":\n" + messages));
        }
        sent += static_cast<std::size_t>(n);
    }
    ++frames_;
}

void VideoWriter::finish() {
    if (socket_ < 0 || child_ <= 0) {
        throw Error(ExitCode::IoError, "MP4 " + file_.string() + " is already finished");
    }
    ::close(socket_);  // end of input: ffmpeg flushes and exits
    socket_ = -1;
    const int status = waitForChild(child_);
    child_ = -1;
    const std::string messages = childMessages();
    std::error_code ec;
    if (status != 0 || frames_ == 0) {
        fs::remove(temporary_, ec);
        throw Error(ExitCode::IoError, "ffmpeg failed to write " + file_.string() + " (it " +
                                           describeStatus(status) + ")" +
                                           (messages.empty() ? "" : ":\n" + messages));
    }
    fs::rename(temporary_, file_, ec);
    if (ec) {
        std::error_code ignored;
        fs::remove(temporary_, ignored);
        throw Error(ExitCode::IoError, "cannot write " + file_.string() + ": " + ec.message());
    }
    if (log_) {
        std::fclose(log_);
        log_ = nullptr;
    }
}

}  // namespace flypath
