#pragma once
/// Which frames an output folder (OUTDIR) may hold: those of one path, at one
/// size and quality, named one way. `flypath render` claims the folder before
/// it renders; `flypath assemble` reads the claim back to know which frames to
/// take and at which rate.
///
/// The claim is the manifest's RenderRecord (render/manifest.h). A render whose
/// path file, size, quality, orientation mode (`--orientation`, or the path's
/// own mode edited) or frame naming differs from the record is refused
/// (exit 2, nothing rendered) with the two ways out: another folder (`-o`), or
/// `--force`, which removes the old frames first. So a folder never mixes
/// frames of two sizes. Renders with the same settings add their selections
/// up (disjoint `--frames` runs, farms); a path whose frame count changed
/// (shortened, lengthened) starts its selection again, and the frames it no
/// longer has are reported (and removed by `--force`).

#include <filesystem>
#include <iosfwd>
#include <memory>
#include <optional>
#include <vector>

#include "render/frame_spec.h"
#include "render/manifest.h"
#include "render/output_layout.h"

namespace flypath {

/// What claimOutputFolder found and did.
struct FolderClaim {
    RenderRecord record;                  ///< as written: the selection merged
    std::vector<FrameRange> staleFrames;  ///< frames in frames/ the path does not have
    bool cleared = false;                 ///< --force removed frames of other settings
    /// The manifest as the claim left it, when it is all the folder records (no
    /// lock-free fragments): the runner plans from it (RenderOptions::claimedManifest)
    /// instead of reading the file again (issue 22: 126 MB at a million frames).
    std::shared_ptr<const RenderManifest> manifest;
};

/// Claims `outDir` for a render described by `record`, whose `selection` is
/// this run's (formatFrameSpec). Under the folder's lock: reads the manifest,
/// refuses (Error(BadInput), nothing changed) when the folder holds frames of
/// another path, size, quality, orientation mode or naming, unless `force`, which removes them
/// (frames, scenes, logs, their manifest entries and assemble's outputs);
/// then writes the record with the selection merged (only when the record or the
/// entries changed, or the file was damaged: at a million frames a write is 126 MB). Frames in
/// frames/ that the path does not have are reported on `err` (removed when `force`). A folder
/// without a record (an older flypath's) is checked by its PNGs' sizes. Throws
/// UnknownManifestVersion for another version's manifest.
FolderClaim claimOutputFolder(const std::filesystem::path& outDir, const RenderRecord& record,
                              bool force, std::ostream& err);

/// The frames `record` selects (its selection over its frame count). Throws
/// Error(BadInput) when the selection does not parse.
std::vector<int> selectedFrames(const RenderRecord& record);

/// The step between a selection's frames: the greatest common divisor of the
/// differences of consecutive ones (4 for `0-96x4`), 1 for a single frame. A
/// stride selection plays at fps / step.
int selectionStep(const std::vector<int>& frames);

/// The naming a record's frames have.
inline FrameNaming namingOf(const RenderRecord& record) {
    return {record.digits, record.startNumber};
}

/// Width and height from a PNG's header, or nothing when `file` is not a PNG.
std::optional<std::pair<int, int>> pngSize(const std::filesystem::path& file);

}  // namespace flypath
