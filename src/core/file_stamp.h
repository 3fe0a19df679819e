#pragma once
/// What stat says about a file that changes whenever the file is written in any
/// ordinary way: its size, its modification time to the nanosecond and its inode.
/// The render manifest records it for every frame it accepted (render/manifest.h), so
/// that a later run trusts a frame whose stamp is unchanged instead of decoding it
/// again, as make, rsync and git trust a file's stat (docs/rendering.md: what that
/// misses).

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

#include "core/unique_fd.h"

namespace flypath {

struct FileStamp {
    std::uint64_t size = 0;
    std::int64_t mtimeSeconds = 0;       ///< st_mtim.tv_sec (>= 0: earlier times are not stamped)
    std::uint32_t mtimeNanoseconds = 0;  ///< st_mtim.tv_nsec, [0, 1e9)
    std::uint64_t inode = 0;

    bool operator==(const FileStamp& o) const {
        return size == o.size && mtimeSeconds == o.mtimeSeconds &&
               mtimeNanoseconds == o.mtimeNanoseconds && inode == o.inode;
    }
    bool operator!=(const FileStamp& o) const { return !(*this == o); }
};

/// The stamp of `file` (links followed); nullopt when it is missing, not a regular
/// file, or dated before 1970.
std::optional<FileStamp> fileStamp(const std::filesystem::path& file);

/// The same for `name` in the folder open as `dirFd` (fstatat: no path walk from the
/// root, one system call a frame when status stamps a million of them).
std::optional<FileStamp> fileStampAt(int dirFd, const char* name);

/// A folder opened for fileStampAt (O_DIRECTORY, O_PATH); not valid() when it cannot
/// be opened, and then every stamp is nullopt.
UniqueFd openStampFolder(const std::filesystem::path& dir);

/// `SIZE SECONDS.NANOSECONDS INODE`, e.g. `1234 1766550000.123456789 98765`: how the
/// manifest writes a stamp (nine digits of nanoseconds, always).
std::string fileStampText(const FileStamp& stamp);
/// Appends fileStampText to `text` (the manifest's writer: no temporary string).
void appendFileStampText(std::string& text, const FileStamp& stamp);

/// fileStampText read back: exactly that layout (decimal digits, no sign or leading
/// zero, nine digits after the point), nullopt otherwise.
std::optional<FileStamp> parseFileStamp(std::string_view text);

}  // namespace flypath
