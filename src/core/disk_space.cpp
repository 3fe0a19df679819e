#include "core/disk_space.h"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <vector>

#include "core/atomic_file.h"
#include "core/unique_fd.h"

namespace flypath {

bool isOutOfSpace(int errorNumber) {
    return errorNumber == ENOSPC || errorNumber == EDQUOT;
}

std::optional<std::string> outOfSpaceReason(const std::filesystem::path& dir,
                                            std::uintmax_t bytes) {
    const std::filesystem::path probe = temporaryFileFor(dir / ".space-probe");
    const UniqueFd fd(::open(probe.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0600));
    if (!fd.valid())
        return isOutOfSpace(errno) ? std::optional<std::string>(std::strerror(errno))
                                   : std::nullopt;
    const std::vector<char> block(64 * 1024, 0);
    int failure = 0;
    for (std::uintmax_t written = 0; written < bytes && failure == 0;) {
        const size_t chunk =
            static_cast<size_t>(std::min<std::uintmax_t>(block.size(), bytes - written));
        const ssize_t n = ::write(fd.get(), block.data(), chunk);
        if (n < 0 && errno == EINTR)
            continue;
        if (n <= 0)
            failure = n < 0 ? errno : ENOSPC;
        else
            written += static_cast<std::uintmax_t>(n);
    }
    // Some file systems (NFS) report a lack of room only when the data go out.
    if (failure == 0 && ::fsync(fd.get()) != 0)
        failure = errno;
    ::unlink(probe.c_str());
    if (isOutOfSpace(failure))
        return std::string(std::strerror(failure));
    return std::nullopt;
}

}  // namespace flypath
