#pragma once
/// Whether a finished frame in frames/ can be taken as whole without decoding it: its
/// file's stamp (core/file_stamp.h: size, mtime to the nanosecond, inode) is the one
/// its manifest entry recorded when the frame was checked and accepted. Otherwise the
/// frame check decodes it (render/png_check.h), and a frame that passes gets a stamp
/// to record. status and the runner's planning ask this for every frame they would
/// count as done or skip: at a million frames a decode each cannot fit in seconds
/// (about 1.5 ms for a 320x240 frame), one fstatat each does.
///
/// The rule, and what it misses, is docs/rendering.md's "Which frames are checked":
/// a file rewritten to the same size with its mtime put back (`touch -r`, or a copy
/// that keeps times over the same inode) is trusted; `--full` (status) decodes every
/// frame whatever its stamp.

#include <filesystem>
#include <optional>

#include "core/file_stamp.h"
#include "core/unique_fd.h"
#include "render/frame_check.h"
#include "render/manifest.h"
#include "render/output_layout.h"

namespace flypath {

/// What verify() found for one frame.
struct VerifiedFrame {
    bool whole = false;    ///< trusted or checked whole; false: missing or broken
    bool decoded = false;  ///< the frame check ran (the stamp was not trusted)
    /// The file's stamp: equal to the entry's when trusted; after a full check, the
    /// stamp to record (nullopt when the file changed while it was read).
    std::optional<FileStamp> stamp;
};

class FrameVerifier {
  public:
    /// Frames of `layout` (its folder opened once: every stamp is an fstatat
    /// relative to it) at `width` x `height`. `full`: trust no stamp.
    FrameVerifier(const OutputLayout& layout, FrameCheck check, int width, int height,
                  bool full = false);

    /// `frame`'s image against `entry` (null: no entry, so no stamp to trust).
    VerifiedFrame verify(int frame, const ManifestEntry* entry) const;

  private:
    OutputLayout layout_;
    FrameCheck check_;
    int width_ = 0, height_ = 0;
    bool full_ = false;
    UniqueFd frames_;
};

/// The stamp to record for a frame just moved into place at `image`: the file's
/// stamp when it equals `beforeCheck` (the stamp of the file that was checked, taken
/// before the check and the rename), nullopt otherwise (then the next run checks it
/// in full).
std::optional<FileStamp> acceptedStamp(const std::optional<FileStamp>& beforeCheck,
                                       const std::filesystem::path& image);

}  // namespace flypath
