#pragma once
/// The names in a folder, read with readdir: std::filesystem's directory_iterator
/// builds a path of every component for each entry (4,500 instructions a file),
/// and frames/ of a million-frame OUTDIR is listed at every run (issue 22).

#include <filesystem>
#include <functional>
#include <string>
#include <string_view>
#include <system_error>
#include <vector>

namespace flypath {

/// One name in a folder, and what readdir says it is.
struct DirectoryName {
    std::string name;
    unsigned char type = 0;  ///< readdir's d_type (DT_REG, DT_LNK, DT_UNKNOWN, ...)
};

/// Every name in `dir` but `.` and `..`, in readdir's order. Empty, with `ec` set,
/// when it cannot be opened or read (as directory_iterator(dir, ec) sets it).
std::vector<DirectoryName> directoryNames(const std::filesystem::path& dir, std::error_code& ec);

/// Calls `visit(name, d_type)` for every name in `dir` but `.` and `..`, in readdir's
/// order, storing none: a million names in a vector cost 0.3 s of allocation (issue 22).
/// `name` is valid during the call only. `ec` is set when `dir` cannot be opened, or a
/// read fails part way (after the names before the failure were visited).
void forEachDirectoryName(
    const std::filesystem::path& dir, std::error_code& ec,
    const std::function<void(std::string_view name, unsigned char type)>& visit);

/// Whether `dir`/`entry` is a regular file, links followed (directory_entry's
/// is_regular_file()): from d_type where it says, by a stat otherwise.
bool isRegularFileEntry(const std::filesystem::path& dir, std::string_view name,
                        unsigned char type);
inline bool isRegularFileEntry(const std::filesystem::path& dir, const DirectoryName& entry) {
    return isRegularFileEntry(dir, entry.name, entry.type);
}

}  // namespace flypath
