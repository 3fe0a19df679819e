#pragma once
/// OUTDIR/manifest.journal (render/manifest.cpp's private helpers): the entries runs
/// have committed since manifest.json was last written whole, one line each, so that
/// a few frames rendered into a large OUTDIR cost a few lines instead of a rewrite of
/// the whole manifest (126 MB at a million frames, issue 22).
///
/// The journal extends exactly one manifest.json: its first line names the `journal`
/// id that manifest.json's head carries, and a manifest.json written whole gets a new
/// id (or none, below kJournalMinFrames), so a journal left behind by a rewrite (its
/// entries merged into it) or by an older flypath (which knows no journal) names
/// another id and is never applied. Layout, one JSON object per line:
///
///     {"flypath_manifest_journal": 1, "extends": "3f2a9c0d17e4b6a5"}
///     {"frame": 7, "hash": "0123456789abcdef", "cpu_seconds": 0.05, "stat": "..."}
///
/// A line cut short by a crash is dropped (named in RenderManifest::dropped()); its
/// frame renders again. Written only under OUTDIR/.lock.

#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>

#include "render/manifest.h"

namespace flypath::manifest_journal {

/// A manifest of fewer frames is rewritten whole at every commit (about 2.5 MB at this
/// size): it carries no journal id, and its files look as they always have.
inline constexpr std::size_t kJournalMinFrames = 20'000;

/// OUTDIR/manifest.journal.
std::filesystem::path journalFile(const std::filesystem::path& outDir);

/// A new journal id: 16 hex digits from the system's random source.
std::string freshJournalId();

/// The `journal` id in the head of `manifest` (the file), read from its first bytes
/// only; nothing when it has none, is not laid out as flypath writes it, or cannot be
/// read. A manifest.json damaged further on is found by the next full read.
std::optional<std::string> journalIdOfFile(const std::filesystem::path& manifest);

/// Applies the entries of `journal` to `manifest` (later lines win) when its first
/// line extends manifest.journalId(); otherwise leaves `manifest` as it is. A missing
/// journal is none. Damaged lines are left out and noted in `manifest`'s dropped().
/// Throws UnknownManifestVersion for another version's journal, Error(IoError) when
/// it exists but cannot be read (not a regular file, larger than the cap).
void applyJournal(RenderManifest& manifest, const std::filesystem::path& journal);

/// Under the lock: appends `entries` to the journal of the manifest whose id is `id`
/// (creating it), when that keeps it within `maxBytes`. False, writing nothing, when
/// the journal extends another manifest, is not a regular file, or would grow past
/// `maxBytes`: then the caller writes the manifest whole. Throws Error(IoError) when
/// the write fails.
bool appendToJournal(const std::filesystem::path& outDir, const std::string& id,
                     const std::map<int, ManifestEntry>& entries, std::uintmax_t maxBytes);

/// Removes the journal (after manifest.json was written whole with its entries).
void removeJournal(const std::filesystem::path& outDir);

}  // namespace flypath::manifest_journal
