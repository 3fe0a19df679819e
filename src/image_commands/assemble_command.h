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
#include "render/frame_spec.h"
#include "render/output_layout.h"
#include "render/render_options.h"

namespace flypath {

/// The default file names inside OUTDIR (render/output_layout.h owns them).
struct AssembleFiles {
    static constexpr const char* gif = OutputLayout::kGif;
    static constexpr const char* mp4 = OutputLayout::kMp4;
    static constexpr const char* sheet = OutputLayout::kSheet;
};

struct AssembleOptions {
    std::filesystem::path outDir;  ///< holds frames/ (the render's OUTDIR)
    /// Output files; unset: OUTDIR/animation.gif, OUTDIR/animation.mp4,
    /// OUTDIR/contact_sheet.png.
    std::optional<std::filesystem::path> gif, mp4, sheet;
    bool noGif = false, noMp4 = false, noSheet = false;
    /// The rate the GIF and MP4 play at; unset: from the manifest's record,
    /// the path's fps divided by the selection's step (`0-96x4` plays at
    /// fps/4), or 24 without a record.
    std::optional<double> fps;
    /// Time of frame 0, for the sheet's labels; unset: the record's, else 0.
    std::optional<double> startTime;
    ContactSheetOptions sheetOptions;
    int crf = kDefaultCrf;  ///< the MP4's H.264 quality (`--crf`, 0-51, lower is better)
    /// Progress on the error stream; unset: a bar when it is a terminal, else
    /// a line per step.
    std::optional<ProgressStyle> progress;
};

struct AssembleResult {
    SequenceResult sequence;
    std::filesystem::path gif, mp4, sheet;  ///< what was (or would have been) written
    /// Frames of the selection (without a record: gaps in the numbers) that
    /// are not in frames/.
    std::vector<FrameRange> missingFrames;
    /// File numbers in frames/ left out: not selected by the record, or
    /// beyond the path's frames.
    std::vector<FrameRange> leftOut;
    double fps = 24.0;  ///< the rate the outputs play at
    /// Ok; ToolMissing when an MP4 was asked for explicitly (--mp4 FILE) and
    /// ffmpeg is not installed; IoError when ffmpeg failed.
    ExitCode code = ExitCode::Ok;
};

/// Assembles OUTDIR/frames into the outputs `options` selects, reading the
/// frames once, in frame order, one at a time. With a manifest record
/// (render/output_folder.h) it takes the frames of the record's path and
/// selection, names what it left out and what is missing, and plays a stride
/// selection at fps / stride. Reports each file written on `out`, progress
/// and warnings (left out, missing, no ffmpeg) on `err`. Throws
/// Error(BadInput) when there are no frames, Error(IoError) when a frame or an
/// output fails, Error(Interrupted) on SIGINT/SIGTERM (temporaries removed,
/// the old outputs kept).
AssembleResult assembleOutputs(const AssembleOptions& options, std::ostream& out,
                               std::ostream& err);

/// assembleOutputs, returning the exit code.
int runAssemble(const AssembleOptions& options, std::ostream& out, std::ostream& err);

/// The lines `assemble` prints for what it wrote.
void printAssembleResult(const AssembleResult& result, std::ostream& out, std::ostream& err);

}  // namespace flypath
