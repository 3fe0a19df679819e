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

void forEachDirectoryName(const fs::path& dir, std::error_code& ec,
                          const std::function<void(std::string_view, unsigned char)>& visit) {
    ec.clear();
    const DirCloser stream{::opendir(dir.c_str())};
    if (!stream.dir) {
        ec.assign(errno, std::generic_category());
        return;
    }
    while (true) {
        errno = 0;
        const dirent* entry = ::readdir(stream.dir);
        if (!entry) {
            if (errno != 0)
                ec.assign(errno, std::generic_category());
            return;
        }
        if (std::strcmp(entry->d_name, ".") == 0 || std::strcmp(entry->d_name, "..") == 0)
            continue;
        visit(entry->d_name, entry->d_type);
    }
}

std::vector<DirectoryName> directoryNames(const fs::path& dir, std::error_code& ec) {
    std::vector<DirectoryName> names;
    forEachDirectoryName(dir, ec, [&names](std::string_view name, unsigned char type) {
        names.push_back({std::string(name), type});
    });
    if (ec)
        names.clear();
    return names;
}

bool isRegularFileEntry(const fs::path& dir, std::string_view name, unsigned char type) {
    if (type == DT_REG)
        return true;
    if (type != DT_LNK && type != DT_UNKNOWN)
        return false;
    std::error_code ec;
    return fs::is_regular_file(dir / name, ec);
}

}  // namespace flypath
