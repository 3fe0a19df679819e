#include "core/atomic_file.h"

#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>
#include <system_error>

#include "core/error.h"

namespace flypath {

namespace fs = std::filesystem;

std::string readWholeFile(const fs::path& file) {
    std::ifstream in(file, std::ios::binary);
    if (!in) {
        throw Error(ExitCode::IoError,
                    "cannot read '" + file.string() + "': " + std::strerror(errno));
    }
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

void writeFileAtomically(const fs::path& file, const std::string& text) {
    std::error_code ec;
    if (fs::exists(file, ec)) {
        std::ifstream in(file, std::ios::binary);
        std::ostringstream old;
        old << in.rdbuf();
        if (in && old.str() == text)
            return;
    }
    if (file.has_parent_path()) {
        fs::create_directories(file.parent_path(), ec);
        if (ec) {
            throw Error(ExitCode::IoError, "cannot create directory '" +
                                               file.parent_path().string() + "': " + ec.message());
        }
    }
    // The pid keeps concurrent writers (two runs into one OUTDIR) apart.
    fs::path temporary = file;
    temporary += ".tmp-" + std::to_string(::getpid());
    {
        std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
        out << text;
        out.flush();
        if (!out) {
            out.close();
            fs::remove(temporary, ec);
            throw Error(ExitCode::IoError, "cannot write '" + temporary.string() + "'");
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
