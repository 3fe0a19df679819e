#pragma once
/// `OUTDIR/manifest.json`: per frame, the content hash of everything that
/// determined its image (see render_runner.h), so a rerun renders only what
/// changed.
///
/// Several runs may share one OUTDIR (disjoint `--frames`, even at the same
/// time): every change is committed under an exclusive flock on
/// `OUTDIR/.lock` by re-reading the file, merging, and replacing it through a
/// temporary name and a rename. Readers never see a half-written file. A
/// manifest of 20,000 frames or more is not rewritten for every few frames: their
/// entries are appended to `OUTDIR/manifest.journal` (render/manifest_journal_pvt.h),
/// which every reader here applies, and which is merged into manifest.json when it
/// grows past a sixteenth of it or manifest.json is written whole anyway.

#include <chrono>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "core/error.h"
#include "core/file_stamp.h"
#include "core/unique_fd.h"

namespace flypath {

/// The `flypath_manifest` version this flypath reads and writes.
constexpr int kManifestVersion = 1;

/// A manifest of another version (a newer flypath's): refused, so that it is
/// never overwritten with a version this flypath knows. Exit code BadInput.
class UnknownManifestVersion : public Error {
  public:
    explicit UnknownManifestVersion(const std::string& message)
        : Error(ExitCode::BadInput, message) {}
};

/// What `flypath render` records about the frames of an OUTDIR (the
/// `"render"` object of manifest.json): which path, at which size and quality,
/// their timing, which frames were selected and how the files are named. An
/// OUTDIR holds frames of one path, size, quality and orientation mode
/// (render/output_folder.h); `flypath assemble` takes its defaults from this.
struct RenderRecord {
    std::string pathFile;  ///< the path file, absolute (as UTF-8: see jsonText)
    /// A content hash of the path file (render/content_hash.h), so that the
    /// same path file at another mount point (a farm node) is the same path;
    /// empty in records of older flypaths.
    std::string pathHash;
    std::string orientation;  ///< the orientation mode rendered
    double fps = 24.0;        ///< the path's frames per second
    double startTime = 0.0;   ///< time of frame 0 in seconds
    int width = 0, height = 0;
    std::string quality;  ///< renderQualityNames(): preview, final
    int frameCount = 0;   ///< frames of the path (0 .. frameCount-1)
    /// The frames selected by the renders of these settings, as a frame spec
    /// (`0-96x4`, `0-9,20-29`; formatFrameSpec); the union when several
    /// renders with these settings selected different frames.
    std::string selection;
    int digits = 4;       ///< frame file names: `frame_` and this many digits (at least)
    int startNumber = 0;  ///< the number in the file name of frame 0 (`--start-number`)

    bool operator==(const RenderRecord& o) const {
        return pathFile == o.pathFile && pathHash == o.pathHash && orientation == o.orientation &&
               fps == o.fps && startTime == o.startTime && width == o.width && height == o.height &&
               quality == o.quality && frameCount == o.frameCount && selection == o.selection &&
               digits == o.digits && startNumber == o.startNumber;
    }
    bool operator!=(const RenderRecord& o) const { return !(*this == o); }
};

/// What the manifest remembers about one finished frame.
struct ManifestEntry {
    std::string hash;  ///< ContentHash hex of the frame's inputs
    /// The renderer process's CPU from the previous frame's close (or its start) to
    /// this frame's close (informational; the chunk rule's measured frame cost).
    double cpuSeconds = 0.0;
    /// The frame file's stamp (size, mtime, inode) when it was accepted and checked
    /// whole, written as `"stat": "SIZE SECONDS.NANOSECONDS INODE"`: a later run
    /// trusts a file whose stamp is the same without decoding it (docs/rendering.md,
    /// "Which frames are checked"). None in manifests of older flypaths, which read
    /// (and drop) the field: such a frame is checked in full.
    std::optional<FileStamp> stamp{};
};

class RenderManifest {
  public:
    /// Parses manifest JSON (nlohmann-json). Throws
    /// Error(IoError) naming `origin` when it is not a flypath manifest (not
    /// JSON, no `flypath_manifest`, no `frames` map), UnknownManifestVersion
    /// when `flypath_manifest` is not kManifestVersion. A damaged entry (a key
    /// that is not a frame number, a hash that is not 16 hex digits, a
    /// cpu_seconds that is not a finite number >= 0) is left out and
    /// described in dropped(); the other entries are kept. A damaged `render`
    /// record is left out the same way.
    static RenderManifest parse(const std::string& text, const std::string& origin);
    /// Loads `file`; a missing file is an empty manifest.
    static RenderManifest load(const std::filesystem::path& file);

    /// The JSON text: `{"flypath_manifest": 1, "hash": "fnv1a-64", ("journal": ID,) "render":
    /// {...}, "frames": {"0": {"hash": "...", "cpu_seconds": 0.12, "stat": "..."},
    /// ...}}` (`stat` only for an entry with a stamp),
    /// frames in order, `render` only when there is a record. Always valid
    /// JSON: bytes of a file name that are not UTF-8 are written as U+FFFD.
    std::string toJson() const;

    const std::optional<RenderRecord>& record() const { return record_; }
    /// The id the journal that extends this manifest names (the head's `journal`);
    /// empty when none may (render/manifest_journal_pvt.h).
    const std::string& journalId() const { return journalId_; }
    void setJournalId(std::string id) { journalId_ = std::move(id); }
    void setRecord(std::optional<RenderRecord> record) { record_ = std::move(record); }
    /// Forgets every frame entry (the record stays).
    void clearFrames() { frames_.clear(); }

    const ManifestEntry* find(int frame) const;
    void set(int frame, ManifestEntry entry) { frames_[frame] = std::move(entry); }
    void erase(int frame) { frames_.erase(frame); }
    /// Takes every entry of `other` (replacing this one's for the same
    /// frames) and what it dropped.
    void mergeFrom(const RenderManifest& other);
    /// The same, taking `other`'s entries without copying them when this one is empty.
    void mergeFrom(RenderManifest&& other);
    /// Adds to dropped(): something left out while reading.
    void noteDropped(std::string what);
    const std::map<int, ManifestEntry>& frames() const { return frames_; }
    /// What parse() left out, one text per entry (e.g. "frame 7: no hash").
    const std::vector<std::string>& dropped() const { return dropped_; }

  private:
    /// parse() for any text: nlohmann's parser over all of it.
    static RenderManifest parseWithNlohmann(const std::string& text, const std::string& origin);

    std::map<int, ManifestEntry> frames_;
    std::optional<RenderRecord> record_;
    std::string journalId_;
    std::vector<std::string> dropped_;
};

/// `text` as a manifest stores it: valid UTF-8, each byte that is not part of
/// a UTF-8 sequence replaced by U+FFFD (what toJson writes), so that a name
/// read back compares equal to jsonText of the same name.
std::string jsonText(const std::string& text);

/// "FILE: left out 2 damaged entries (frame 7: no hash, ...); their frames
/// render again", naming at most five; empty when nothing was dropped.
std::string describeDroppedEntries(const RenderManifest& manifest,
                                   const std::filesystem::path& file);

/// An exclusive flock on `OUTDIR/.lock`, held for the object's lifetime.
class OutputDirLock {
  public:
    explicit OutputDirLock(const std::filesystem::path& outDir);

  private:
    UniqueFd fd_;  ///< the lock file, locked; closing it unlocks
};

/// `OUTDIR/manifest.json`.
std::filesystem::path manifestFile(const std::filesystem::path& outDir);

/// Under the lock: records `entry` for `frame`. A journaled manifest gets a line
/// in its journal; otherwise the manifest on disk is read (with its journal and any
/// lock-free fragments: loadOutputManifest), `frame` set, and the whole written back
/// atomically (writeManifest). Other frames' entries, including those another run
/// wrote meanwhile, are kept; a damaged file is replaced. Throws
/// UnknownManifestVersion (writing nothing) for another version's manifest.
void commitManifestEntry(const std::filesystem::path& outDir, int frame,
                         const ManifestEntry& entry);

/// Under the lock (held by the caller): the manifest on disk with its journal, empty
/// when it is missing or damaged (a warning for `err` in `problem`), throwing
/// UnknownManifestVersion for another version's.
RenderManifest loadManifestForUpdate(const std::filesystem::path& outDir, std::string& problem);

/// commitManifestEntry for several frames in one locked commit.
void commitManifestEntries(const std::filesystem::path& outDir,
                           const std::map<int, ManifestEntry>& entries);

/// Under the lock (held by the caller): writes `manifest` whole as OUTDIR/manifest.json,
/// atomically, and retires the journal (whose entries `manifest` must hold: it was
/// read with loadManifestForUpdate or loadOutputManifest). Gives `manifest` a new
/// journal id when it has 20,000 frames or more, none otherwise.
void writeManifest(const std::filesystem::path& outDir, RenderManifest& manifest);

// The lock-free mode, for shared filesystems whose locks are local to each
// node (NFS mounted with `nolock` or `local_lock=flock`): every run writes
// only its own fragment, OUTDIR/manifest.d/MACHINE-PID.json (same format),
// replaced atomically as it goes, and readers merge them. No flock anywhere.

/// OUTDIR/manifest.d.
std::filesystem::path manifestFragmentsDir(const std::filesystem::path& outDir);

/// Whether manifest.d holds a fragment (a `.json` file).
bool hasManifestFragments(const std::filesystem::path& outDir);

/// What OUTDIR records: manifest.json (with its journal, which extends it) and
/// every fragment in manifest.d merged, applied oldest file first, so that for a
/// frame several files hold the most recently written one wins. A damaged fragment is skipped and
/// named in dropped(); another version's manifest or fragment throws
/// UnknownManifestVersion; a missing file is empty.
RenderManifest loadOutputManifest(const std::filesystem::path& outDir);

/// Where one run records the frames it finished: manifest.json under the
/// lock (commitManifestEntries), or, lock-free, its own fragment.
class ManifestWriter {
  public:
    ManifestWriter(std::filesystem::path outDir, bool lockFree);
    /// Records `entries`. Throws Error(IoError) when the file cannot be written.
    void commit(const std::map<int, ManifestEntry>& entries);

  private:
    std::filesystem::path outDir_;
    bool lockFree_ = false;
    RenderManifest written_;  ///< lock-free: everything this run recorded
};

/// When BatchedManifestWriter::flush writes what is pending.
enum class ManifestFlush {
    IfDue,  ///< only once the batch interval has passed since the last write
    Now,    ///< whatever is pending, now (the end of a run)
};

/// A ManifestWriter that records finished frames in batches. Rewriting the
/// manifest after every frame would cost O(frames^2) on long paths, so
/// frames reach it at most kManifestBatchInterval late: a frame whose entry
/// is lost (SIGKILL within that interval) is only rendered again.
class BatchedManifestWriter {
  public:
    static constexpr std::chrono::milliseconds kManifestBatchInterval{1000};

    BatchedManifestWriter(std::filesystem::path outDir, bool lockFree);
    /// Records `entries` at once (frames reused before anything renders).
    void commitNow(const std::map<int, ManifestEntry>& entries);
    /// Queues a finished frame's entry for the next flush.
    void add(int frame, ManifestEntry entry) { pending_[frame] = std::move(entry); }
    /// Writes the pending entries (see ManifestFlush). Throws Error(IoError)
    /// when the file cannot be written; the entries stay pending and the
    /// next flush (after another interval) tries again.
    void flush(ManifestFlush when);

  private:
    ManifestWriter writer_;
    std::map<int, ManifestEntry> pending_;  ///< finished, not yet in the manifest
    std::chrono::steady_clock::time_point lastWrite_ = std::chrono::steady_clock::now();
};

}  // namespace flypath
