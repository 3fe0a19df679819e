#pragma once
/// The frames' entries of manifest.json as bytes (render/manifest.cpp's private
/// helpers): written in one pass exactly as nlohmann's dump(2) writes them, and read
/// back in one pass when the file is laid out as flypath writes it. A manifest of a
/// million frames is about 80 MB: nlohmann's lexer and DOM took 1.1 s to read it and
/// its number formatting 1.3 s to write it (issue 22). Anything laid out otherwise
/// (edited by hand, damaged, hostile) goes through nlohmann's parser, as before.

#include <map>
#include <optional>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

#include "render/manifest.h"

namespace flypath::manifest_entries {

/// `\n  "frames": {`: where toJson's frames object opens (the root's last key).
inline constexpr std::string_view kFramesOpen = "\n  \"frames\": {";

/// Appends `"N": {"hash": ..., "cpu_seconds": ...}` for each frame, in order (and
/// `"stat": "SIZE SECONDS.NANOSECONDS INODE"` last for an entry with a stamp),
/// separated and indented as Json::dump(2) separates and indents an object's members
/// at depth 2 (the bytes the manifest has always had): the caller writes the braces.
void appendEntries(std::string& text, const std::map<int, ManifestEntry>& frames);

/// The entry for one frame from its JSON object (`hash`, optional `cpu_seconds` and
/// `stat`), or nothing and `problem` says why ("no hash", ...).
std::optional<ManifestEntry> readEntry(const nlohmann::json& value, std::string& problem);

/// Appends one line per frame, `{"frame": N, "hash": "...", "cpu_seconds": S, "stat":
/// "..."}` and a newline (`stat` only for an entry with a stamp): the entries of
/// OUTDIR/manifest.journal (render/manifest_journal_pvt.h).
void appendJournalLines(std::string& text, const std::map<int, ManifestEntry>& frames);

/// A manifest's text cut where its frames' entries begin.
struct SplitText {
    /// Everything before the entries, closed as an empty frames object
    /// (`... "frames": {}\n}`): for nlohmann's parser, which checks it.
    std::string head;
    std::map<int, ManifestEntry> frames;  ///< the entries, every one valid
};

/// The head of a manifest laid out as flypath writes it: everything before the frames'
/// entries, closed as an empty frames object (SplitText::head), when its one "frames" key
/// opens them as toJson writes it; nothing otherwise. `entriesAt`, when given, receives
/// where the entries begin. The head is only cut out: whether it is JSON is the caller's.
std::optional<std::string> headAsWritten(std::string_view text, std::size_t* entriesAt = nullptr);

/// The entries of `text` read in one pass, when they are laid out exactly as
/// appendEntries writes them (canonical frame numbers, 16-hex-digit hashes,
/// cpu_seconds of at most 15 digits, no exponent, a stamp as parseFileStamp reads it) and the file
/// ends with the frames object and the root; nullopt otherwise (then nlohmann parses it all). The
/// head is only cut out here: whether it is JSON is the caller's to check.
std::optional<SplitText> splitAsWritten(const std::string& text);

}  // namespace flypath::manifest_entries
