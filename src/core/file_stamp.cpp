#include "core/file_stamp.h"

#include <fcntl.h>
#include <sys/stat.h>

#include <cerrno>
#include <charconv>

namespace flypath {

namespace {

std::optional<FileStamp> stampOf(const struct stat& st) {
    if (!S_ISREG(st.st_mode) || st.st_mtim.tv_sec < 0 || st.st_size < 0)
        return std::nullopt;
    FileStamp stamp;
    stamp.size = static_cast<std::uint64_t>(st.st_size);
    stamp.mtimeSeconds = static_cast<std::int64_t>(st.st_mtim.tv_sec);
    stamp.mtimeNanoseconds = static_cast<std::uint32_t>(st.st_mtim.tv_nsec);
    stamp.inode = static_cast<std::uint64_t>(st.st_ino);
    return stamp;
}

template <typename Number>
void appendNumber(std::string& text, Number value) {
    char digits[24];
    text.append(digits, std::to_chars(digits, digits + sizeof digits, value).ptr);
}

/// A decimal number without sign or leading zero, up to `stop` (or the end).
template <typename Number>
bool readNumber(std::string_view& text, char stop, Number& value) {
    const std::size_t end = stop ? text.find(stop) : text.size();
    if (end == std::string_view::npos || end == 0 || (text[0] == '0' && end > 1))
        return false;
    for (std::size_t i = 0; i < end; ++i) {
        if (text[i] < '0' || text[i] > '9')
            return false;
    }
    const auto [ptr, ec] = std::from_chars(text.data(), text.data() + end, value);
    if (ec != std::errc() || ptr != text.data() + end)
        return false;
    text.remove_prefix(stop ? end + 1 : end);
    return true;
}

}  // namespace

std::optional<FileStamp> fileStamp(const std::filesystem::path& file) {
    struct stat st {};
    if (::stat(file.c_str(), &st) != 0)
        return std::nullopt;
    return stampOf(st);
}

std::optional<FileStamp> fileStampAt(int dirFd, const char* name) {
    struct stat st {};
    if (dirFd < 0 || ::fstatat(dirFd, name, &st, 0) != 0)
        return std::nullopt;
    return stampOf(st);
}

UniqueFd openStampFolder(const std::filesystem::path& dir) {
    int fd = -1;
    do {
        fd = ::open(dir.c_str(), O_PATH | O_DIRECTORY | O_CLOEXEC);
    } while (fd < 0 && errno == EINTR);
    return UniqueFd(fd);
}

void appendFileStampText(std::string& text, const FileStamp& stamp) {
    appendNumber(text, stamp.size);
    text += ' ';
    appendNumber(text, stamp.mtimeSeconds);
    text += '.';
    char nine[9];
    std::uint32_t ns = stamp.mtimeNanoseconds;
    for (int i = 8; i >= 0; --i, ns /= 10)
        nine[i] = static_cast<char>('0' + ns % 10);
    text.append(nine, sizeof nine);
    text += ' ';
    appendNumber(text, stamp.inode);
}

std::string fileStampText(const FileStamp& stamp) {
    std::string text;
    appendFileStampText(text, stamp);
    return text;
}

std::optional<FileStamp> parseFileStamp(std::string_view text) {
    FileStamp stamp;
    if (!readNumber(text, ' ', stamp.size) || !readNumber(text, '.', stamp.mtimeSeconds))
        return std::nullopt;
    constexpr std::size_t kNine = 9;
    if (text.size() < kNine + 1 || text[kNine] != ' ')
        return std::nullopt;
    std::uint32_t ns = 0;
    for (std::size_t i = 0; i < kNine; ++i) {
        if (text[i] < '0' || text[i] > '9')
            return std::nullopt;
        ns = ns * 10 + static_cast<std::uint32_t>(text[i] - '0');
    }
    stamp.mtimeNanoseconds = ns;
    text.remove_prefix(kNine + 1);
    if (!readNumber(text, '\0', stamp.inode) || !text.empty())
        return std::nullopt;
    return stamp;
}

}  // namespace flypath
