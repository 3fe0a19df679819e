#include "core/input_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "core/error.h"
#include "core/unique_fd.h"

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
}  // namespace

std::string readInputFile(const std::filesystem::path& file, const std::string& what,
                          std::uintmax_t maxBytes) {
    const auto fail = [&](const std::string& reason) -> Error {
        return Error(ExitCode::BadInput, what + " " + reason);
    };
    // O_NONBLOCK: opening a FIFO with no writer would otherwise wait forever.
    // It changes nothing for a regular file, the only kind read below.
    const UniqueFd fd(::open(file.c_str(), O_RDONLY | O_CLOEXEC | O_NOCTTY | O_NONBLOCK));
    if (fd.get() < 0) {
        if (errno == ENOENT || errno == ENOTDIR)
            throw fail("does not exist");
        throw fail(std::string("cannot be read: ") + std::strerror(errno));
    }
    struct stat status {};
    if (::fstat(fd.get(), &status) != 0)
        throw fail(std::string("cannot be read: ") + std::strerror(errno));
    if (S_ISDIR(status.st_mode))
        throw fail("is a directory");
    if (!S_ISREG(status.st_mode))
        throw fail(std::string("is not a regular file (") + kindOfFile(status.st_mode) + ")");
    const auto tooLarge = [&](std::uintmax_t size) {
        return fail("is " + std::to_string(size) + " bytes, more than the limit of " +
                    describeSize(maxBytes));
    };
    if (static_cast<std::uintmax_t>(status.st_size) > maxBytes)
        throw tooLarge(static_cast<std::uintmax_t>(status.st_size));

    std::string text;
    text.reserve(static_cast<std::size_t>(status.st_size));
    char buffer[65536];
    while (true) {
        const ssize_t n = ::read(fd.get(), buffer, sizeof buffer);
        if (n < 0 && errno == EINTR)
            continue;
        if (n < 0)
            throw fail(std::string("cannot be read: ") + std::strerror(errno));
        if (n == 0)
            break;
        text.append(buffer, static_cast<std::size_t>(n));
        if (text.size() > maxBytes)  // it grew while being read
            throw tooLarge(text.size());
    }
    return text;
}

}  // namespace flypath
