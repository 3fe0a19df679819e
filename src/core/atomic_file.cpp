#include "core/atomic_file.h"

#include <fcntl.h>
#include <signal.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <system_error>

#include "core/error.h"

namespace flypath {

namespace fs = std::filesystem;

namespace {

/// What every temporary name holds, followed by the writer's pid.
constexpr const char* kTemporaryMark = ".tmp-";

std::string temporarySuffix() {
    return kTemporaryMark + std::to_string(::getpid());
}

}  // namespace

std::optional<std::string> tryReadWholeFile(const fs::path& file) {
    std::ifstream in(file, std::ios::binary);
    if (!in)
        return std::nullopt;
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

std::string readWholeFile(const fs::path& file) {
    std::optional<std::string> text = tryReadWholeFile(file);
    if (!text) {
        throw Error(ExitCode::IoError,
                    "cannot read '" + file.string() + "': " + std::strerror(errno));
    }
    return std::move(*text);
}

void syncFile(const fs::path& file) {
    const int fd = ::open(file.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0 || ::fsync(fd) != 0) {
        const int saved = errno;
        if (fd >= 0)
            ::close(fd);
        throw Error(ExitCode::IoError,
                    "cannot write '" + file.string() + "': " + std::strerror(saved));
    }
    ::close(fd);
}

fs::path temporaryFileFor(const fs::path& file) {
    fs::path temporary = file;
    temporary += temporarySuffix();
    return temporary;
}

fs::path temporaryFileKeepingExtension(const fs::path& file) {
    return file.parent_path() /
           (file.stem().string() + temporarySuffix() + file.extension().string());
}

bool isStaleTemporary(const fs::path& file) {
    const std::string name = file.filename().string();
    const size_t mark = name.find(kTemporaryMark);
    if (mark == std::string::npos)
        return false;
    const long pid = std::strtol(name.c_str() + mark + std::strlen(kTemporaryMark), nullptr, 10);
    if (pid <= 0 || pid == ::getpid())
        return false;
    return ::kill(static_cast<pid_t>(pid), 0) != 0 && errno == ESRCH;
}

bool isOwnTemporary(const fs::path& file) {
    const std::string name = file.filename().string();
    const size_t mark = name.find(kTemporaryMark);
    if (mark == std::string::npos)
        return false;
    const char* digits = name.c_str() + mark + std::strlen(kTemporaryMark);
    char* end = nullptr;
    const long pid = std::strtol(digits, &end, 10);
    return end != digits && pid == ::getpid();
}

void writeFileAtomically(const fs::path& file, const std::string& text) {
    std::error_code ec;
    if (fs::exists(file, ec) && tryReadWholeFile(file) == text)
        return;
    if (file.has_parent_path()) {
        fs::create_directories(file.parent_path(), ec);
        if (ec) {
            throw Error(ExitCode::IoError, "cannot create directory '" +
                                               file.parent_path().string() + "': " + ec.message());
        }
    }
    const fs::path temporary = temporaryFileFor(file);
    {
        std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
        out << text;
        out.flush();
        if (!out) {
            const int reason = errno;  // the failed write's, e.g. ENOSPC
            out.close();
            fs::remove(temporary, ec);
            errno = reason;
            throw Error(ExitCode::IoError,
                        "cannot write '" + temporary.string() + "': " + std::strerror(reason));
        }
    }
    fs::rename(temporary, file, ec);
    if (ec) {
        std::error_code ignored;
        fs::remove(temporary, ignored);
        throw Error(ExitCode::IoError, "cannot rename '" + temporary.string() + "' to '" +
                                           file.string() + "': " + ec.message());
    }
}

}  // namespace flypath
