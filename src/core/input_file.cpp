#include "core/input_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <vector>

#include "core/error.h"

namespace flypath {
namespace {

/// "64 MiB" for whole MiB, else the byte count.
std::string describeSize(std::uintmax_t bytes) {
    constexpr std::uintmax_t kMiB = 1024 * 1024;
    if (bytes % kMiB == 0)
        return std::to_string(bytes / kMiB) + " MiB";
    return std::to_string(bytes) + " bytes";
}

const char* kindOfFile(mode_t mode) {
    if (S_ISCHR(mode))
        return "a character device";
    if (S_ISBLK(mode))
        return "a block device";
    if (S_ISFIFO(mode))
        return "a pipe";
    if (S_ISSOCK(mode))
        return "a socket";
    return "a special file";
}

void setProblem(FileProblem& problem, FileProblem::Kind kind, std::string reason) {
    problem.kind = kind;
    problem.reason = std::move(reason);
}

void setReadError(FileProblem& problem, int error) {
    setProblem(problem, FileProblem::Kind::Unreadable,
               std::string("cannot be read: ") + std::strerror(error));
}

void setTooLarge(FileProblem& problem, std::uintmax_t size, std::uintmax_t maxBytes) {
    setProblem(
        problem, FileProblem::Kind::TooLarge,
        "is " + std::to_string(size) + " bytes, more than the limit of " + describeSize(maxBytes));
}

/// read() that goes on after EINTR; -1 with errno set on failure.
ssize_t readSome(int fd, char* buffer, std::size_t size) {
    while (true) {
        const ssize_t n = ::read(fd, buffer, size);
        if (n >= 0 || errno != EINTR)
            return n;
    }
}

}  // namespace

UniqueFd openRegularFile(const std::filesystem::path& file, FileProblem& problem,
                         std::uintmax_t* size) {
    problem = {};
    // O_NONBLOCK: opening a FIFO with no writer would otherwise wait forever.
    // It changes nothing for a regular file, the only kind read afterwards.
    UniqueFd fd(::open(file.c_str(), O_RDONLY | O_CLOEXEC | O_NOCTTY | O_NONBLOCK));
    if (!fd.valid()) {
        if (errno == ENOENT || errno == ENOTDIR)
            setProblem(problem, FileProblem::Kind::Missing, "does not exist");
        else
            setReadError(problem, errno);
        return fd;
    }
    struct stat status {};
    if (::fstat(fd.get(), &status) != 0) {
        setReadError(problem, errno);
        return UniqueFd();
    }
    if (S_ISDIR(status.st_mode)) {
        setProblem(problem, FileProblem::Kind::Directory, "is a directory");
        return UniqueFd();
    }
    if (!S_ISREG(status.st_mode)) {
        setProblem(problem, FileProblem::Kind::Special,
                   std::string("is not a regular file (") + kindOfFile(status.st_mode) + ")");
        return UniqueFd();
    }
    if (size)
        *size = static_cast<std::uintmax_t>(status.st_size);
    return fd;
}

std::optional<std::string> readRegularFile(const std::filesystem::path& file,
                                           std::uintmax_t maxBytes, FileProblem& problem) {
    std::uintmax_t size = 0;
    const UniqueFd fd = openRegularFile(file, problem, &size);
    if (!fd.valid())
        return std::nullopt;
    if (size > maxBytes) {
        setTooLarge(problem, size, maxBytes);
        return std::nullopt;
    }
    std::string text;
    text.reserve(static_cast<std::size_t>(size));
    char buffer[65536];
    while (true) {
        const ssize_t n = readSome(fd.get(), buffer, sizeof buffer);
        if (n < 0) {
            setReadError(problem, errno);
            return std::nullopt;
        }
        if (n == 0)
            break;
        text.append(buffer, static_cast<std::size_t>(n));
        if (text.size() > maxBytes) {  // it grew while being read
            setTooLarge(problem, text.size(), maxBytes);
            return std::nullopt;
        }
    }
    return text;
}

bool readRegularFileInPieces(const std::filesystem::path& file,
                             const std::function<void(std::uintmax_t size)>& start,
                             const std::function<void(std::string_view)>& consume,
                             FileProblem& problem) {
    std::uintmax_t size = 0;
    const UniqueFd fd = openRegularFile(file, problem, &size);
    if (!fd.valid())
        return false;
    if (start)
        start(size);
    std::vector<char> buffer(std::size_t{1} << 20);
    std::uintmax_t total = 0;
    while (true) {
        const ssize_t n = readSome(fd.get(), buffer.data(), buffer.size());
        if (n < 0) {
            setReadError(problem, errno);
            return false;
        }
        if (n == 0)
            break;
        total += static_cast<std::uintmax_t>(n);
        if (total > size)
            break;  // grew: reported below, before it is consumed
        consume(std::string_view(buffer.data(), static_cast<std::size_t>(n)));
    }
    if (total != size) {
        setProblem(problem, FileProblem::Kind::Unreadable, "changed size while being read");
        return false;
    }
    return true;
}

std::string readInputFile(const std::filesystem::path& file, const std::string& what,
                          std::uintmax_t maxBytes) {
    FileProblem problem;
    std::optional<std::string> text = readRegularFile(file, maxBytes, problem);
    if (!text)
        throw Error(ExitCode::BadInput, what + " " + problem.reason);
    return std::move(*text);
}

}  // namespace flypath
