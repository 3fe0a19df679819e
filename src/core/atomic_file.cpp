#include "core/atomic_file.h"

#include <fcntl.h>
#include <signal.h>
#include <unistd.h>

#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <string_view>
#include <system_error>

#include "core/error.h"
#include "core/interrupt_cleanup.h"
#include "core/unique_fd.h"

namespace flypath {

namespace fs = std::filesystem;

namespace {

/// What every temporary name holds, followed by the writer's pid and
/// machine id.
constexpr const char* kTemporaryMark = ".tmp-";
constexpr std::size_t kMachineIdDigits = 12;

std::string temporarySuffix() {
    return kTemporaryMark + std::to_string(::getpid()) + "-" + processMachineId();
}

std::string firstLine(const char* file) {
    std::string line;
    std::ifstream in(file);
    std::getline(in, line);
    return line;
}

std::string machineId() {
    char host[256] = {};
    ::gethostname(host, sizeof host - 1);
    std::error_code ec;
    // "pid:[4026531836]": the pid namespace pids are numbered in.
    const std::string pidNamespace = fs::read_symlink("/proc/self/ns/pid", ec).string();
    const std::string id = std::string(host) + '\n' + firstLine("/proc/sys/kernel/random/boot_id") +
                           '\n' + pidNamespace;
    std::uint64_t hash = 0xcbf29ce484222325ULL;  // FNV-1a 64: stable across builds
    for (const unsigned char c : id)
        hash = (hash ^ c) * 0x100000001b3ULL;
    char hex[17];
    std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(hash));
    return std::string(hex, kMachineIdDigits);
}

}  // namespace

std::optional<std::string> tryReadWholeFile(const fs::path& file, std::uintmax_t maxBytes) {
    FileProblem problem;
    return readRegularFile(file, maxBytes, problem);
}

std::string readWholeFile(const fs::path& file, std::uintmax_t maxBytes) {
    FileProblem problem;
    std::optional<std::string> text = readRegularFile(file, maxBytes, problem);
    if (!text)
        throw Error(ExitCode::IoError, "'" + file.string() + "' " + problem.reason);
    return std::move(*text);
}

void syncFile(const fs::path& file) {
    const UniqueFd fd(::open(file.c_str(), O_RDONLY | O_CLOEXEC));
    if (!fd.valid() || ::fsync(fd.get()) != 0) {
        throw Error(ExitCode::IoError,
                    "cannot write '" + file.string() + "': " + std::strerror(errno));
    }
}

const std::string& processMachineId() {
    // Fixed for the process's life: computed once.
    static const std::string id = machineId();
    return id;
}

fs::path temporaryFileFor(const fs::path& file) {
    noteTemporaryFolder(file.has_parent_path() ? file.parent_path() : fs::path("."));
    fs::path temporary = file;
    temporary += temporarySuffix();
    return temporary;
}

fs::path temporaryFileKeepingExtension(const fs::path& file) {
    noteTemporaryFolder(file.has_parent_path() ? file.parent_path() : fs::path("."));
    return file.parent_path() /
           (file.stem().string() + temporarySuffix() + file.extension().string());
}

std::string_view lastPartOf(const fs::path& file) {
    const std::string& native = file.native();
    const size_t slash = native.rfind('/');
    return std::string_view(native).substr(slash == std::string::npos ? 0 : slash + 1);
}

bool isStaleTemporary(const fs::path& file) {
    if (lastPartOf(file).find(kTemporaryMark) == std::string_view::npos)
        return false;
    const std::string name = file.filename().string();
    const size_t mark = name.find(kTemporaryMark);
    const char* const digits = name.c_str() + mark + std::strlen(kTemporaryMark);
    char* end = nullptr;
    const long pid = std::strtol(digits, &end, 10);
    if (end == digits || *end != '-' ||
        name.compare(static_cast<std::size_t>(end + 1 - name.c_str()), kMachineIdDigits,
                     processMachineId()) != 0) {
        return false;  // another machine's, or the old form without one: never provably dead
    }
    if (pid <= 0 || pid == ::getpid())
        return false;
    return ::kill(static_cast<pid_t>(pid), 0) != 0 && errno == ESRCH;
}

bool isOwnTemporary(const fs::path& file) {
    if (lastPartOf(file).find(kTemporaryMark) == std::string_view::npos)
        return false;
    const std::string name = file.filename().string();
    const size_t mark = name.find(kTemporaryMark);
    const char* digits = name.c_str() + mark + std::strlen(kTemporaryMark);
    char* end = nullptr;
    const long pid = std::strtol(digits, &end, 10);
    return end != digits && pid == ::getpid();
}

void writeFileAtomically(const fs::path& file, const std::string& text) {
    std::error_code ec;
    // An unchanged file is left alone (its mtime too); a file of another size is not
    // read to find out (a manifest of a million frames is 126 MB).
    if (fs::is_regular_file(file, ec) && fs::file_size(file, ec) == text.size() && !ec &&
        tryReadWholeFile(file) == text)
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
