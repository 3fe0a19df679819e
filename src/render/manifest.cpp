#include "render/manifest.h"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <optional>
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

namespace {

/// A whole non-negative decimal number that fits an int: digits only.
std::optional<int> frameNumber(const std::string& text) {
    int value = 0;
    if (text.empty() || text.find_first_not_of("0123456789") != std::string::npos)
        return std::nullopt;
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (ec != std::errc() || end != text.data() + text.size())
        return std::nullopt;
    return value;
}

/// ContentHash::hex(): 16 lowercase hex digits (also what keeps toJson's
/// unescaped strings valid JSON).
bool isContentHash(const std::string& text) {
    return text.size() == 16 && text.find_first_not_of("0123456789abcdef") == std::string::npos;
}

/// The entry for one frame, or why it is not one.
std::optional<ManifestEntry> readEntry(const YAML::Node& value, std::string& problem) {
    if (!value.IsMap()) {
        problem = "not an object";
        return std::nullopt;
    }
    const YAML::Node hash = value["hash"];
    if (!hash || !hash.IsScalar()) {
        problem = "no hash";
        return std::nullopt;
    }
    if (!isContentHash(hash.Scalar())) {
        problem = "hash '" + hash.Scalar().substr(0, 40) + "' is not 16 hex digits";
        return std::nullopt;
    }
    ManifestEntry entry;
    entry.hash = hash.Scalar();
    if (const YAML::Node cpu = value["cpu_seconds"]) {
        double seconds = -1.0;
        if (cpu.IsScalar()) {
            const std::string& text = cpu.Scalar();
            char* end = nullptr;
            seconds = std::strtod(text.c_str(), &end);
            if (text.empty() || end != text.c_str() + text.size())
                seconds = -1.0;
        }
        if (!std::isfinite(seconds) || seconds < 0.0) {
            problem = "cpu_seconds is not a number >= 0";
            return std::nullopt;
        }
        entry.cpuSeconds = seconds;
    }
    return entry;
}

}  // namespace

RenderManifest RenderManifest::parse(const std::string& text, const std::string& origin) {
    RenderManifest manifest;
    try {
        const YAML::Node root = YAML::Load(text);
        if (!root.IsMap() || !root["flypath_manifest"] || !root["frames"] ||
            !root["frames"].IsMap()) {
            throw Error(ExitCode::IoError, "'" + origin + "' is not a flypath render manifest");
        }
        const YAML::Node version = root["flypath_manifest"];
        const std::string versionText = version.IsScalar() ? version.Scalar() : "?";
        if (versionText != std::to_string(kManifestVersion)) {
            throw UnknownManifestVersion(
                "'" + origin + "' is a render manifest of version " + versionText.substr(0, 40) +
                "; this flypath reads and writes version " + std::to_string(kManifestVersion) +
                " only: render into another folder, or delete the file to render every frame "
                "again");
        }
        for (const auto& item : root["frames"]) {
            const std::string key = item.first.IsScalar() ? item.first.Scalar() : "?";
            const std::optional<int> frame = frameNumber(key);
            if (!frame) {
                manifest.dropped_.push_back("'" + key.substr(0, 40) + "' is not a frame number");
                continue;
            }
            const std::string name = "frame " + std::to_string(*frame);
            std::string problem;
            const std::optional<ManifestEntry> entry = readEntry(item.second, problem);
            if (!entry) {
                manifest.dropped_.push_back(name + ": " + problem);
            } else if (!manifest.frames_.emplace(*frame, *entry).second) {
                manifest.dropped_.push_back(name + ": given twice (the first kept)");
            }
        }
    } catch (const YAML::Exception& e) {
        throw Error(ExitCode::IoError,
                    "'" + origin + "' is not a valid render manifest: " + e.what());
    }
    return manifest;
}

std::string describeDroppedEntries(const RenderManifest& manifest, const fs::path& file) {
    const std::vector<std::string>& dropped = manifest.dropped();
    if (dropped.empty())
        return "";
    constexpr std::size_t kShown = 5;
    std::string text = file.string() + ": left out " + std::to_string(dropped.size()) +
                       (dropped.size() == 1 ? " damaged entry (" : " damaged entries (");
    for (std::size_t i = 0; i < dropped.size() && i < kShown; ++i)
        text += (i ? ", " : "") + dropped[i];
    text += dropped.size() > kShown ? ", ...)" : ")";
    return text +
           (dropped.size() == 1 ? "; its frame renders again" : "; their frames render again");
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

void RenderManifest::noteDropped(std::string what) {
    dropped_.push_back(std::move(what));
}

void RenderManifest::mergeFrom(const RenderManifest& other) {
    for (const auto& [frame, entry] : other.frames_)
        frames_[frame] = entry;
    dropped_.insert(dropped_.end(), other.dropped_.begin(), other.dropped_.end());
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
        // With the fragments of lock-free runs: the file written now is the
        // newest, so it must hold their entries too.
        manifest = loadOutputManifest(outDir);
    } catch (const UnknownManifestVersion&) {
        throw;  // never overwrite another version's manifest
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

fs::path manifestFragmentsDir(const fs::path& outDir) {
    return outDir / "manifest.d";
}

RenderManifest loadOutputManifest(const fs::path& outDir) {
    std::vector<std::pair<fs::file_time_type, fs::path>> files;
    std::error_code ec;
    const fs::path main = manifestFile(outDir);
    if (fs::exists(main, ec))
        files.emplace_back(fs::last_write_time(main, ec), main);
    for (const auto& entry : fs::directory_iterator(manifestFragmentsDir(outDir), ec)) {
        if (entry.path().extension() == ".json" && entry.is_regular_file(ec))
            files.emplace_back(entry.last_write_time(ec), entry.path());
    }
    std::sort(files.begin(), files.end());
    RenderManifest merged;
    for (const auto& [time, file] : files) {
        if (file == main) {
            merged.mergeFrom(RenderManifest::load(file));  // its errors are the caller's
            continue;
        }
        try {
            merged.mergeFrom(RenderManifest::load(file));
        } catch (const UnknownManifestVersion&) {
            throw;
        } catch (const Error& e) {
            merged.noteDropped(std::string(e.what()) + " (a fragment: skipped)");
        }
    }
    return merged;
}

ManifestWriter::ManifestWriter(fs::path outDir, bool lockFree)
    : outDir_(std::move(outDir)), lockFree_(lockFree) {}

void ManifestWriter::commit(const std::map<int, ManifestEntry>& entries) {
    if (!lockFree_) {
        commitManifestEntries(outDir_, entries);
        return;
    }
    for (const auto& [frame, entry] : entries)
        written_.set(frame, entry);
    const fs::path fragment = manifestFragmentsDir(outDir_) /
                              (processMachineId() + "-" + std::to_string(::getpid()) + ".json");
    writeFileAtomically(fragment, written_.toJson());
}

}  // namespace flypath
