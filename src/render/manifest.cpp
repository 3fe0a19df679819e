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
#include <functional>
#include <limits>
#include <optional>
#include <system_error>

#include <nlohmann/json.hpp>

#include "core/atomic_file.h"
#include "core/error.h"
#include "render/manifest_entries_pvt.h"
#include "render/manifest_journal_pvt.h"
#include "render/output_layout.h"

namespace flypath {

namespace fs = std::filesystem;

namespace {
/// About 12 million frames' entries: a manifest larger than that (or /dev/zero
/// linked in its place) is refused rather than read until memory runs out.
constexpr std::uintmax_t kMaxManifestBytes = std::uintmax_t{1} << 30;
/// Bytes that are not UTF-8 become U+FFFD: the output is always valid JSON.
constexpr auto kReplace = nlohmann::ordered_json::error_handler_t::replace;
}  // namespace

fs::path manifestFile(const fs::path& outDir) {
    return OutputLayout(outDir).manifest();
}

namespace {

// ordered: messages name damaged entries in file order, and the file keeps its order.
using Json = nlohmann::ordered_json;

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

/// The `render` record, or why it is not one.
std::optional<RenderRecord> readRecord(const nlohmann::json& value, std::string& problem) {
    problem.clear();
    if (!value.is_object()) {
        problem = "not an object";
        return std::nullopt;
    }
    RenderRecord record;
    auto text = [&](const char* key, std::string& field) {
        const auto it = value.find(key);
        if (it == value.end() || !it->is_string())
            problem = problem.empty() ? std::string("no ") + key + " text" : problem;
        else
            field = it->get<std::string>();
    };
    auto number = [&](const char* key, double& field) {
        const auto it = value.find(key);
        if (it == value.end() || !it->is_number() || !std::isfinite(it->get<double>()))
            problem = problem.empty() ? std::string("no ") + key + " number" : problem;
        else
            field = it->get<double>();
    };
    auto whole = [&](const char* key, int& field, int min) {
        const auto it = value.find(key);
        if (it == value.end() || !it->is_number_integer() || it->get<long long>() < min ||
            it->get<long long>() > std::numeric_limits<int>::max())
            problem = problem.empty() ? std::string("no ") + key + " whole number" : problem;
        else
            field = it->get<int>();
    };
    text("path", record.pathFile);
    if (const auto hash = value.find("path_hash"); hash != value.end() && hash->is_string())
        record.pathHash = hash->get<std::string>();
    text("orientation", record.orientation);
    number("fps", record.fps);
    number("start_time", record.startTime);
    text("quality", record.quality);
    whole("frame_count", record.frameCount, 1);
    text("selection", record.selection);
    whole("digits", record.digits, 1);
    whole("start_number", record.startNumber, 0);
    const auto size = value.find("size");
    if (size == value.end() || !size->is_array() || size->size() != 2 ||
        !(*size)[0].is_number_integer() || !(*size)[1].is_number_integer() ||
        (*size)[0].get<long long>() < 1 || (*size)[1].get<long long>() < 1 ||
        (*size)[0].get<long long>() > std::numeric_limits<int>::max() ||
        (*size)[1].get<long long>() > std::numeric_limits<int>::max()) {
        problem = problem.empty() ? "no size [width, height]" : problem;
    } else {
        record.width = (*size)[0].get<int>();
        record.height = (*size)[1].get<int>();
    }
    if (problem.empty() && !(record.fps > 0.0))
        problem = "fps is not > 0";
    if (!problem.empty())
        return std::nullopt;
    return record;
}

Json recordJson(const RenderRecord& record) {
    return Json{{"path", jsonText(record.pathFile)},
                {"path_hash", record.pathHash},
                {"orientation", jsonText(record.orientation)},
                {"fps", record.fps},
                {"start_time", record.startTime},
                {"size", {record.width, record.height}},
                {"quality", jsonText(record.quality)},
                {"frame_count", record.frameCount},
                {"selection", jsonText(record.selection)},
                {"digits", record.digits},
                {"start_number", record.startNumber}};
}

}  // namespace

std::string jsonText(const std::string& text) {
    // nlohmann's own replacement, so that what is compared is what is written.
    return Json::parse(Json(text).dump(-1, ' ', false, kReplace)).get<std::string>();
}

namespace {

/// Builds the manifest's JSON as nlohmann's DOM parser would, except the members of
/// the root's "frames" object: each is handed to `onEntry` as soon as it is complete
/// and never stored, so a manifest of a million frames parses in one pass, in file
/// order, without the linear key lookups of an ordered object (issue 22: status took
/// 27 s at 200,000 frames). The DOM is nlohmann::json (a std::map per object), so a
/// hostile file with many keys elsewhere costs log n per key too.
class ManifestSax : public nlohmann::json_sax<nlohmann::json> {
  public:
    using Dom = nlohmann::json;
    using OnEntry = std::function<void(const std::string& key, const Dom& value)>;
    explicit ManifestSax(OnEntry onEntry) : onEntry_(std::move(onEntry)) {}

    Dom& root() { return root_; }
    const std::string& error() const { return error_; }

    bool null() override { return place(Dom(nullptr)); }
    bool boolean(bool value) override { return place(Dom(value)); }
    bool number_integer(number_integer_t value) override { return place(Dom(value)); }
    bool number_unsigned(number_unsigned_t value) override { return place(Dom(value)); }
    bool number_float(number_float_t value, const string_t&) override { return place(Dom(value)); }
    bool string(string_t& value) override { return place(Dom(std::move(value))); }
    bool binary(binary_t&) override { return place(Dom()); }  // never in JSON text
    bool start_object(std::size_t) override { return open(Dom::object()); }
    bool start_array(std::size_t) override { return open(Dom::array()); }
    bool key(string_t& value) override {
        key_ = std::move(value);
        return true;
    }
    bool end_object() override { return close(); }
    bool end_array() override { return close(); }
    bool parse_error(std::size_t, const std::string&,
                     const nlohmann::detail::exception& e) override {
        error_ = e.what();
        return false;
    }

  private:
    struct Open {
        Dom* value;
        std::string key;  ///< the key it sits at in its parent object
    };

    /// Where the next value goes: the root, an array, an object at key_, or
    /// (a member of "frames") entry_.
    Dom* slot() {
        if (stack_.empty())
            return &root_;
        Dom* parent = stack_.back().value;
        if (parent == frames_) {
            entryKey_ = key_;
            entry_ = Dom();
            return &entry_;
        }
        if (parent->is_array()) {
            parent->push_back(Dom());
            return &parent->back();
        }
        return &(*parent)[key_];
    }
    bool place(Dom value) {
        const bool frameEntry = !stack_.empty() && stack_.back().value == frames_;
        *slot() = std::move(value);
        if (frameEntry)
            onEntry_(entryKey_, entry_);
        return true;
    }
    bool open(Dom value) {
        const bool framesObject = stack_.size() == 1 && stack_.back().value->is_object() &&
                                  key_ == "frames" && value.is_object();
        Dom* at = slot();
        *at = std::move(value);
        stack_.push_back({at, key_});
        if (framesObject)
            frames_ = at;
        return true;
    }
    bool close() {
        const Open closed = stack_.back();
        stack_.pop_back();
        if (!stack_.empty() && stack_.back().value == frames_ && frames_ && closed.value == &entry_)
            onEntry_(entryKey_, entry_);
        if (closed.value == frames_)
            frames_ = nullptr;  // a later "frames" key replaces it as a DOM parser would
        return true;
    }

    OnEntry onEntry_;
    Dom root_;
    std::vector<Open> stack_;
    std::string key_;
    Dom* frames_ = nullptr;
    Dom entry_;
    std::string entryKey_;
    std::string error_;
};

}  // namespace

RenderManifest RenderManifest::parse(const std::string& text, const std::string& origin) {
    // As flypath writes it, the frames' entries are read in one pass and nlohmann
    // parses only the head (with its frames left empty); otherwise it parses it all.
    std::optional<manifest_entries::SplitText> split = manifest_entries::splitAsWritten(text);
    if (split) {
        try {
            RenderManifest manifest = parseWithNlohmann(split->head, origin);
            if (manifest.frames_.empty()) {
                manifest.frames_ = std::move(split->frames);
            } else {  // after the entries of a hostile head's own "frames"
                for (auto& [frame, entry] : split->frames)
                    manifest.frames_.insert_or_assign(frame, std::move(entry));
            }
            return manifest;
        } catch (const Error&) {
            // Read it all, for the message's position (or another version's refusal).
        }
    }
    return parseWithNlohmann(text, origin);
}

RenderManifest RenderManifest::parseWithNlohmann(const std::string& text,
                                                 const std::string& origin) {
    RenderManifest manifest;
    // Entries in file order; for a frame named twice the later one wins, as in a DOM.
    ManifestSax sax([&manifest](const std::string& key, const ManifestSax::Dom& value) {
        const std::optional<int> frame = frameNumber(key);
        if (!frame) {
            manifest.dropped_.push_back("'" + jsonText(key).substr(0, 40) +
                                        "' is not a frame number");
            return;
        }
        std::string problem;
        std::optional<ManifestEntry> entry = manifest_entries::readEntry(value, problem);
        if (!entry) {
            manifest.frames_.erase(*frame);
            manifest.dropped_.push_back("frame " + std::to_string(*frame) + ": " + problem);
        } else {
            manifest.frames_.insert_or_assign(manifest.frames_.end(), *frame, std::move(*entry));
        }
    });
    if (!ManifestSax::Dom::sax_parse(text, &sax)) {
        throw Error(ExitCode::IoError,
                    "'" + origin + "' is not a valid render manifest: " + sax.error());
    }
    const ManifestSax::Dom& root = sax.root();
    if (!root.is_object() || !root.contains("flypath_manifest") || !root.contains("frames") ||
        !root["frames"].is_object()) {
        throw Error(ExitCode::IoError, "'" + origin + "' is not a flypath render manifest");
    }
    const ManifestSax::Dom& version = root["flypath_manifest"];
    if (!version.is_number_integer() || version.get<long long>() != kManifestVersion) {
        throw UnknownManifestVersion(
            "'" + origin + "' is a render manifest of version " +
            (version.is_string() ? version.get<std::string>().substr(0, 40)
                                 : version.dump(-1, ' ', false, kReplace).substr(0, 40)) +
            "; this flypath reads and writes version " + std::to_string(kManifestVersion) +
            " only: render into another folder, or delete the file to render every frame "
            "again");
    }
    if (const auto id = root.find("journal"); id != root.end() && id->is_string())
        manifest.journalId_ = id->get<std::string>();
    // The record's problems come first in dropped(), as they always have.
    if (const auto record = root.find("render"); record != root.end()) {
        std::string problem;
        manifest.record_ = readRecord(*record, problem);
        if (!manifest.record_)
            manifest.dropped_.insert(manifest.dropped_.begin(), "the render record: " + problem);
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
    return parse(readWholeFile(file, kMaxManifestBytes), file.string());
}

std::string RenderManifest::toJson() const {
    Json root = {{"flypath_manifest", kManifestVersion}, {"hash", "fnv1a-64"}};
    if (!journalId_.empty())
        root["journal"] = jsonText(journalId_);
    if (record_)
        root["render"] = recordJson(*record_);
    root["frames"] = Json::object();
    std::string text = root.dump(2, ' ', false, kReplace);
    if (frames_.empty())
        return text + "\n";
    // The frames written here exactly as dump(2) writes them (the file's bytes have
    // not changed), in one pass: an ordered object looks each key up linearly, which
    // made writing a manifest of n frames cost n^2 (issue 22).
    constexpr const char* kEmptyFramesEnd = "{}\n}";
    text.resize(text.size() - std::strlen(kEmptyFramesEnd));
    text += "{";
    manifest_entries::appendEntries(text, frames_);
    text += "\n  }\n}\n";
    return text;
}

void RenderManifest::noteDropped(std::string what) {
    dropped_.push_back(std::move(what));
}

void RenderManifest::mergeFrom(RenderManifest&& other) {
    if (!frames_.empty() || !dropped_.empty() || record_) {
        mergeFrom(static_cast<const RenderManifest&>(other));
        return;
    }
    *this = std::move(other);  // the first file read: nothing to merge into
}

void RenderManifest::mergeFrom(const RenderManifest& other) {
    for (const auto& [frame, entry] : other.frames_)
        frames_[frame] = entry;
    if (other.record_)  // the newer file's record (a fragment's, when it has one)
        record_ = other.record_;
    if (!other.journalId_.empty())
        journalId_ = other.journalId_;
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
    fd_.reset(::open(file.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644));
    if (!fd_.valid()) {
        throw Error(ExitCode::IoError,
                    "cannot open lock file '" + file.string() + "': " + std::strerror(errno));
    }
    // Closing the descriptor (fd_'s destructor) releases the flock.
    while (::flock(fd_.get(), LOCK_EX) != 0) {
        if (errno == EINTR)
            continue;
        throw Error(ExitCode::IoError,
                    "cannot lock '" + file.string() + "': " + std::strerror(errno));
    }
}

RenderManifest loadManifestForUpdate(const fs::path& outDir, std::string& problem) {
    problem.clear();
    try {
        RenderManifest manifest = RenderManifest::load(manifestFile(outDir));
        manifest_journal::applyJournal(manifest, manifest_journal::journalFile(outDir));
        return manifest;
    } catch (const UnknownManifestVersion&) {
        throw;  // never overwrite another version's manifest
    } catch (const Error& e) {
        // A damaged manifest only costs re-renders: start again.
        problem = e.what();
        return {};
    }
}

void writeManifest(const fs::path& outDir, RenderManifest& manifest) {
    manifest.setJournalId(manifest.frames().size() >= manifest_journal::kJournalMinFrames
                              ? manifest_journal::freshJournalId()
                              : std::string());
    writeFileAtomically(manifestFile(outDir), manifest.toJson());
    manifest_journal::removeJournal(outDir);
}

namespace {

/// Under the lock: `entries` appended to the journal of manifest.json, when it has
/// one and the journal stays within a sixteenth of it (every reader parses the whole
/// journal, line by line with nlohmann's parser: it is kept small). False when the
/// manifest must be written whole.
bool appendToManifestJournal(const fs::path& outDir, const std::map<int, ManifestEntry>& entries) {
    const fs::path file = manifestFile(outDir);
    const std::optional<std::string> id = manifest_journal::journalIdOfFile(file);
    std::error_code ec;
    const std::uintmax_t size = id ? fs::file_size(file, ec) : 0;
    if (!id || ec)
        return false;
    constexpr std::uintmax_t kMinJournalBytes = 1 << 20;
    return manifest_journal::appendToJournal(outDir, *id, entries,
                                             std::max(size / 16, kMinJournalBytes));
}

}  // namespace

void commitManifestEntries(const fs::path& outDir, const std::map<int, ManifestEntry>& entries) {
    const OutputDirLock lock(outDir);
    if (appendToManifestJournal(outDir, entries))
        return;
    RenderManifest manifest;
    try {
        // With its journal and the fragments of lock-free runs: the file written now
        // is the newest, so it must hold their entries too.
        manifest = loadOutputManifest(outDir);
    } catch (const UnknownManifestVersion&) {
        throw;  // never overwrite another version's manifest
    } catch (const Error&) {
        // A damaged manifest only costs re-renders: start again from these entries.
    }
    for (const auto& [frame, entry] : entries)
        manifest.set(frame, entry);
    writeManifest(outDir, manifest);
}

void commitManifestEntry(const fs::path& outDir, int frame, const ManifestEntry& entry) {
    commitManifestEntries(outDir, {{frame, entry}});
}

fs::path manifestFragmentsDir(const fs::path& outDir) {
    return outDir / "manifest.d";
}

bool hasManifestFragments(const fs::path& outDir) {
    std::error_code ec;
    for (const auto& entry : fs::directory_iterator(manifestFragmentsDir(outDir), ec)) {
        if (entry.path().extension() == ".json")
            return true;
    }
    return false;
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
            RenderManifest manifest = RenderManifest::load(file);  // its errors are the caller's
            manifest_journal::applyJournal(manifest, manifest_journal::journalFile(outDir));
            merged.mergeFrom(std::move(manifest));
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

BatchedManifestWriter::BatchedManifestWriter(fs::path outDir, bool lockFree)
    : writer_(std::move(outDir), lockFree) {}

void BatchedManifestWriter::commitNow(const std::map<int, ManifestEntry>& entries) {
    writer_.commit(entries);
}

void BatchedManifestWriter::flush(ManifestFlush when) {
    if (pending_.empty())
        return;
    const auto now = std::chrono::steady_clock::now();
    if (when == ManifestFlush::IfDue && now - lastWrite_ < kManifestBatchInterval)
        return;
    lastWrite_ = now;
    writer_.commit(pending_);
    pending_.clear();
}

}  // namespace flypath
