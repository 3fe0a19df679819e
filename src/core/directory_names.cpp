#include "core/directory_names.h"

#include <dirent.h>

#include <cerrno>
#include <cstring>

namespace flypath {

namespace fs = std::filesystem;

namespace {

/// Closes the DIR* on every way out.
struct DirCloser {
    DIR* dir;
    ~DirCloser() {
        if (dir)
            ::closedir(dir);
    }
};

}  // namespace

std::vector<DirectoryName> directoryNames(const fs::path& dir, std::error_code& ec) {
    ec.clear();
    std::vector<DirectoryName> names;
    const DirCloser stream{::opendir(dir.c_str())};
    if (!stream.dir) {
        ec.assign(errno, std::generic_category());
        return names;
    }
    while (true) {
        errno = 0;
        const dirent* entry = ::readdir(stream.dir);
        if (!entry) {
            if (errno != 0) {
                ec.assign(errno, std::generic_category());
                names.clear();
            }
            return names;
        }
        if (std::strcmp(entry->d_name, ".") == 0 || std::strcmp(entry->d_name, "..") == 0)
            continue;
        names.push_back({entry->d_name, entry->d_type});
    }
}

bool isRegularFileEntry(const fs::path& dir, const DirectoryName& entry) {
    if (entry.type == DT_REG)
        return true;
    if (entry.type != DT_LNK && entry.type != DT_UNKNOWN)
        return false;
    std::error_code ec;
    return fs::is_regular_file(dir / entry.name, ec);
}

}  // namespace flypath
