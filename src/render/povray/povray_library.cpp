#include "render/povray/povray_library.h"

#include <system_error>

#include "core/atomic_file.h"
#include "core/error.h"
#include "render/povray/povray.h"

namespace flypath {

namespace fs = std::filesystem;

PovrayLibrary::PovrayLibrary(const OutputLayout& layout, const fs::path& folder)
    : layout_(layout), folder_(folder) {
    const OutputLayout relative;  // as povray, working in OUTDIR, names things
    ini_ = temporaryFileKeepingExtension(relative.povDir() / "povray.ini");
    fs::path named = folder_;
    if (!povrayIniCanName(folder_)) {
        link_ = temporaryFileFor(relative.povDir() / "scene-folder");
        std::error_code ec;
        fs::remove(layout_.root() / link_, ec);
        fs::create_directory_symlink(folder_, layout_.root() / link_, ec);
        if (ec) {
            throw Error(ExitCode::IoError, "cannot create the link '" +
                                               (layout_.root() / link_).string() + "' to '" +
                                               folder_.string() + "': " + ec.message());
        }
        named = link_;
    }
    writeFileAtomically(layout_.root() / ini_, povrayLibraryIniText(named));
}

PovrayLibrary::~PovrayLibrary() {
    std::error_code ec;
    fs::remove(layout_.root() / ini_, ec);
    if (!link_.empty())
        fs::remove(layout_.root() / link_, ec);
}

fs::path PovrayLibrary::iniFile() const {
    return ini_;
}

std::string PovrayLibrary::withRealFolder(std::string line) const {
    if (link_.empty())
        return line;
    const std::string name = link_.string();
    for (size_t at = line.find(name); at != std::string::npos;
         at = line.find(name, at + folder_.string().size())) {
        line.replace(at, name.size(), folder_.string());
    }
    return line;
}

}  // namespace flypath
