#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <limits>
#include <random>
#include <string_view>
#include <system_error>

#include <nlohmann/json.hpp>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/input_file.h"
#include "core/unique_fd.h"
#include "render/manifest_entries_pvt.h"
#include "render/manifest_journal_pvt.h"

namespace flypath::manifest_journal {

namespace fs = std::filesystem;

namespace {

constexpr int kJournalVersion = 1;
/// A head larger than this is not one flypath wrote (its record is a few hundred bytes).
constexpr std::size_t kMaxHeadBytes = 64 * 1024;
/// The same cap as manifest.json's.
constexpr std::uintmax_t kMaxJournalBytes = std::uintmax_t{1} << 30;

std::string headerLine(const std::string& id) {
    return "{\"flypath_manifest_journal\": " + std::to_string(kJournalVersion) +
           ", \"extends\": " + nlohmann::json(id).dump() + "}\n";
}

/// Up to `count` bytes of `fd` from `offset`: fewer at the end of the file, nothing
/// when a read fails.
std::string readAt(int fd, std::size_t count, off_t offset) {
    std::string bytes(count, '\0');
    std::size_t got = 0;
    while (got < count) {
        const ssize_t n =
            ::pread(fd, bytes.data() + got, count - got, offset + static_cast<off_t>(got));
        if (n < 0 && errno == EINTR)
            continue;
        if (n < 0)
            return {};
        if (n == 0)
            break;
        got += static_cast<std::size_t>(n);
    }
    bytes.resize(got);
    return bytes;
}

void writeAll(int fd, std::string_view bytes, const fs::path& file) {
    while (!bytes.empty()) {
        const ssize_t n = ::write(fd, bytes.data(), bytes.size());
        if (n < 0 && errno == EINTR)
            continue;
        if (n < 0) {
            throw Error(ExitCode::IoError,
                        "cannot append to '" + file.string() + "': " + std::strerror(errno));
        }
        bytes.remove_prefix(static_cast<std::size_t>(n));
    }
}

/// One entry line's frame and entry into `manifest`, or a note of why it is none.
void applyLine(RenderManifest& manifest, std::string_view line, std::size_t number,
               const fs::path& journal) {
    const std::string where = journal.filename().string() + " line " + std::to_string(number);
    const nlohmann::json value = nlohmann::json::parse(line, nullptr, false);
    const auto frame = value.is_object() ? value.find("frame") : value.end();
    if (!value.is_object() || frame == value.end() || !frame->is_number_integer() ||
        frame->get<long long>() < 0 || frame->get<long long>() > std::numeric_limits<int>::max()) {
        manifest.noteDropped(where + ": not a frame's entry");
        return;
    }
    std::string problem;
    std::optional<ManifestEntry> entry = manifest_entries::readEntry(value, problem);
    const int at = frame->get<int>();
    if (!entry) {
        manifest.erase(at);  // its latest entry is unknown: the frame is checked again
        manifest.noteDropped(where + " (frame " + std::to_string(at) + "): " + problem);
        return;
    }
    manifest.set(at, std::move(*entry));
}

}  // namespace

fs::path journalFile(const fs::path& outDir) {
    return outDir / "manifest.journal";
}

std::string freshJournalId() {
    std::random_device source;
    const std::uint64_t id = (std::uint64_t{source()} << 32) ^ source();
    char text[17];
    std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(id));
    return text;
}

std::optional<std::string> journalIdOfFile(const fs::path& manifest) {
    FileProblem problem;
    const UniqueFd fd = openRegularFile(manifest, problem);
    if (!fd.valid())
        return std::nullopt;
    const std::optional<std::string> head =
        manifest_entries::headAsWritten(readAt(fd.get(), kMaxHeadBytes, 0));
    if (!head)
        return std::nullopt;
    const nlohmann::json root = nlohmann::json::parse(*head, nullptr, false);
    if (!root.is_object())
        return std::nullopt;
    const auto version = root.find("flypath_manifest");
    const auto id = root.find("journal");
    if (version == root.end() || !version->is_number_integer() ||
        version->get<long long>() != kManifestVersion || id == root.end() || !id->is_string() ||
        id->get<std::string>().empty())
        return std::nullopt;
    return id->get<std::string>();
}

void applyJournal(RenderManifest& manifest, const fs::path& journal) {
    std::error_code ec;
    if (manifest.journalId().empty() || !fs::exists(fs::symlink_status(journal, ec)))
        return;
    FileProblem problem;
    const std::optional<std::string> text = readRegularFile(journal, kMaxJournalBytes, problem);
    if (!text) {
        manifest.noteDropped("'" + journal.string() + "' " + problem.reason +
                             ": the frames it records are left out");
        return;
    }
    const std::string_view all = *text;
    const std::size_t firstEnd = std::min(all.find('\n'), all.size());
    const nlohmann::json header = nlohmann::json::parse(all.substr(0, firstEnd), nullptr, false);
    const auto version =
        header.is_object() ? header.find("flypath_manifest_journal") : header.end();
    if (!header.is_object() || version == header.end()) {
        manifest.noteDropped("'" + journal.string() +
                             "' does not start as a manifest journal: the frames it records "
                             "are left out");
        return;
    }
    if (!version->is_number_integer() || version->get<long long>() != kJournalVersion) {
        throw UnknownManifestVersion(
            "'" + journal.string() + "' is a manifest journal of another version (" +
            version->dump(-1, ' ', false, nlohmann::json::error_handler_t::replace).substr(0, 40) +
            "); this flypath reads and writes version " + std::to_string(kJournalVersion) +
            " only: render into another folder, or delete the file to render its frames again");
    }
    const auto extends = header.find("extends");
    if (extends == header.end() || !extends->is_string() ||
        extends->get<std::string>() != manifest.journalId())
        return;  // left behind by a rewrite of manifest.json: its entries are in it
    std::size_t number = 1;
    for (std::size_t at = firstEnd + 1; at < all.size(); ++number) {
        const std::size_t end = std::min(all.find('\n', at), all.size());
        if (end > at)
            applyLine(manifest, all.substr(at, end - at), number + 1, journal);
        at = end + 1;
    }
}

bool appendToJournal(const fs::path& outDir, const std::string& id,
                     const std::map<int, ManifestEntry>& entries, std::uintmax_t maxBytes) {
    std::string lines;
    manifest_entries::appendJournalLines(lines, entries);
    const fs::path file = journalFile(outDir);
    // Never through a link, never blocking on a FIFO: nothing in OUTDIR redirects a write.
    const UniqueFd fd(
        ::open(file.c_str(), O_RDWR | O_APPEND | O_NOFOLLOW | O_NONBLOCK | O_CLOEXEC));
    if (!fd.valid()) {
        if (errno != ENOENT)
            return false;
        const std::string text = headerLine(id) + lines;
        if (text.size() > maxBytes)
            return false;
        writeFileAtomically(file, text);
        return true;
    }
    struct stat st {};
    if (::fstat(fd.get(), &st) != 0 || !S_ISREG(st.st_mode))
        return false;
    const auto size = static_cast<std::uintmax_t>(st.st_size);
    if (size + lines.size() + 1 > maxBytes)
        return false;
    const std::string header = headerLine(id);
    if (readAt(fd.get(), header.size(), 0) != header)
        return false;
    // After a write cut short (a crash, a full disk), the next entry starts a line of its own.
    if (size > 0 && readAt(fd.get(), 1, static_cast<off_t>(size - 1)) != "\n")
        lines.insert(0, 1, '\n');
    writeAll(fd.get(), lines, file);
    return true;
}

void removeJournal(const fs::path& outDir) {
    std::error_code ec;
    fs::remove(journalFile(outDir), ec);  // one left behind names an id no manifest has
}

}  // namespace flypath::manifest_journal
