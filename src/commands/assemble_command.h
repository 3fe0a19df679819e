#pragma once
/// `flypath assemble OUTDIR`: the finished frames of a render
/// (OUTDIR/frames/frame_NNNN.png) into an animated GIF, an MP4 and a contact
/// sheet. `flypath render` calls assembleOutputs() at the end unless
/// `--no-assemble`.

#include <filesystem>
#include <optional>
#include <ostream>

#include <vector>

#include "core/error.h"
#include "image/sequence_types.h"

namespace flypath {

/// The default file names inside OUTDIR.
struct AssembleFiles {
    static constexpr const char* gif = "animation.gif";
    static constexpr const char* mp4 = "animation.mp4";
    static constexpr const char* sheet = "contact_sheet.png";
};

struct AssembleOptions {
    std::filesystem::path outDir;  ///< holds frames/ (the render's OUTDIR)
    /// Output files; unset: OUTDIR/animation.gif, OUTDIR/animation.mp4,
    /// OUTDIR/contact_sheet.png.
    std::optional<std::filesystem::path> gif, mp4, sheet;
    bool noGif = false, noMp4 = false, noSheet = false;
    double fps = 24.0;       ///< the path's fps (`flypath render` passes it)
    double startTime = 0.0;  ///< time of frame 0, for the sheet's labels
    ContactSheetOptions sheetOptions;
};

struct AssembleResult {
    SequenceResult sequence;
    std::filesystem::path gif, mp4, sheet;  ///< what was (or would have been) written
    std::vector<int> missingFrames;         ///< gaps in the frame numbers
    /// Ok; ToolMissing when an MP4 was asked for explicitly (--mp4 FILE) and
    /// ffmpeg is not installed; IoError when ffmpeg failed.
    ExitCode code = ExitCode::Ok;
};

/// Assembles OUTDIR/frames into the outputs `options` selects, reading the
/// frames once, in frame order, one at a time. Reports each file written on
/// `out` and warnings (gaps, no ffmpeg) on `err`. Throws Error(BadInput) when
/// there are no frames, Error(IoError) when a frame or an output fails.
AssembleResult assembleOutputs(const AssembleOptions& options, std::ostream& out,
                               std::ostream& err);

/// assembleOutputs, returning the exit code.
int runAssemble(const AssembleOptions& options, std::ostream& out, std::ostream& err);

/// The lines `assemble` prints for what it wrote.
void printAssembleResult(const AssembleResult& result, double fps, std::ostream& out,
                         std::ostream& err);

}  // namespace flypath
