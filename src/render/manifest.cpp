#include "render/manifest.h"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <system_error>

#include <yaml-cpp/yaml.h>

#include "core/atomic_file.h"
#include "core/error.h"
#include "render/output_layout.h"

namespace flypath {

namespace fs = std::filesystem;

fs::path manifestFile(const fs::path& outDir) {
    return OutputLayout(outDir).manifest();
}

RenderManifest RenderManifest::parse(const std::string& text, const std::string& origin) {
    RenderManifest manifest;
    try {
        const YAML::Node root = YAML::Load(text);
        if (!root.IsMap() || !root["flypath_manifest"] || !root["frames"] ||
            !root["frames"].IsMap()) {
            throw Error(ExitCode::IoError, "'" + origin + "' is not a flypath render manifest");
        }
        for (const auto& item : root["frames"]) {
            const int frame = item.first.as<int>();
            ManifestEntry entry;
            entry.hash = item.second["hash"].as<std::string>();
            if (item.second["cpu_seconds"]) {
                entry.cpuSeconds = item.second["cpu_seconds"].as<double>();
            }
            if (frame < 0)
                throw Error(ExitCode::IoError, "negative frame");
            manifest.frames_[frame] = entry;
        }
    } catch (const YAML::Exception& e) {
        throw Error(ExitCode::IoError,
                    "'" + origin + "' is not a valid render manifest: " + e.what());
    }
    return manifest;
}

RenderManifest RenderManifest::load(const fs::path& file) {
    std::error_code ec;
    if (!fs::exists(file, ec))
        return {};
    return parse(readWholeFile(file), file.string());
}

std::string RenderManifest::toJson() const {
    std::string json = "{\n  \"flypath_manifest\": 1,\n  \"hash\": \"fnv1a-64\",\n  \"frames\": {";
    bool first = true;
    for (const auto& [frame, entry] : frames_) {
        char cpu[32];
        std::snprintf(cpu, sizeof cpu, "%.3f", entry.cpuSeconds);
        // Hashes are hex digits: nothing in them needs escaping.
        json += first ? "\n" : ",\n";
        json += "    \"" + std::to_string(frame) + "\": {\"hash\": \"" + entry.hash +
                "\", \"cpu_seconds\": " + cpu + "}";
        first = false;
    }
    json += first ? "}\n}\n" : "\n  }\n}\n";
    return json;
}

const ManifestEntry* RenderManifest::find(int frame) const {
    const auto it = frames_.find(frame);
    return it == frames_.end() ? nullptr : &it->second;
}

OutputDirLock::OutputDirLock(const fs::path& outDir) {
    std::error_code ec;
    fs::create_directories(outDir, ec);
    const fs::path file = OutputLayout(outDir).lock();
    fd_ = ::open(file.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (fd_ < 0) {
        throw Error(ExitCode::IoError,
                    "cannot open lock file '" + file.string() + "': " + std::strerror(errno));
    }
    while (::flock(fd_, LOCK_EX) != 0) {
        if (errno == EINTR)
            continue;
        const int saved = errno;
        ::close(fd_);
        throw Error(ExitCode::IoError,
                    "cannot lock '" + file.string() + "': " + std::strerror(saved));
    }
}

OutputDirLock::~OutputDirLock() {
    if (fd_ >= 0)
        ::close(fd_);  // closing releases the flock
}

RenderManifest commitManifestEntries(const fs::path& outDir,
                                     const std::map<int, ManifestEntry>& entries) {
    const OutputDirLock lock(outDir);
    RenderManifest manifest;
    try {
        manifest = RenderManifest::load(manifestFile(outDir));
    } catch (const Error&) {
        // A damaged manifest only costs re-renders: start again from these entries.
    }
    for (const auto& [frame, entry] : entries)
        manifest.set(frame, entry);
    writeFileAtomically(manifestFile(outDir), manifest.toJson());
    return manifest;
}

RenderManifest commitManifestEntry(const fs::path& outDir, int frame, const ManifestEntry& entry) {
    return commitManifestEntries(outDir, {{frame, entry}});
}

}  // namespace flypath
