#pragma once
/// `flypath compare PATH.yaml --modes squad,euler[,...]`: one path under
/// several orientation modes, side by side and in numbers.
///
/// Layout of OUTDIR (default out/<path file's name>-compare):
///   report/motion.csv              per frame and mode: speed, acceleration, deviation
///   report/summary.csv, summary.txt  the summary table
///   report/angular_speed.png, angular_acceleration.png, deviation.png
///   report/image_difference.csv    per frame, each mode's frame against the first's
///                                  (rendered only)
///   <mode>/                        the render runner's OUTDIR for that mode (frames/, pov/,
///                                  logs/, manifest.json), so reruns resume and re-render only
///                                  changes; one folder per mode, so that no folder mixes modes
///   side_by_side/frame_NNNN.png    a panel per mode, then a heat map per further mode
///   heatmaps/<mode>/frame_NNNN.png the heat maps of the side-by-side frames, one by one
///   compare.gif, compare.mp4, compare_sheet.png (a stride selection plays at fps / stride)
///   report/index.html              the report page (image_commands/report_pages.h)
/// NNNN is named as `render` names a path's frames (compareFrameNaming).
/// `--no-render` writes report/ only (the same file names, from sampled poses).

#include <filesystem>
#include <functional>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "commands/clearance_check.h"
#include "image/sequence_types.h"
#include "path/camera_path.h"
#include "render/mode_renderer.h"
#include "render/output_layout.h"

namespace flypath {

/// The fixed names inside OUTDIR.
struct CompareFiles {
    static constexpr const char* reportDir = "report";
    static constexpr const char* sideBySideDir = "side_by_side";
    static constexpr const char* gif = "compare.gif";
    static constexpr const char* mp4 = "compare.mp4";
    static constexpr const char* sheet = "compare_sheet.png";
    static constexpr const char* imageDifferenceCsv = "image_difference.csv";
    /// heatmaps/<mode>/frame_NNNN.png: each further mode against the first.
    static constexpr const char* heatmapsDir = "heatmaps";
};

struct CompareOptions {
    std::filesystem::path pathFile;
    std::vector<std::string> modes;  ///< at least two, distinct; the first is the reference
    std::filesystem::path outDir;    ///< empty: out/<path file's stem>-compare
    /// `--frames` spec: the frames rendered and composed side by side (the
    /// motion report always covers every frame); empty: all.
    std::string frames;
    bool noRender = false;  ///< the report only, from sampled poses
    /// `--quiet`: only errors and the summary table on `out` (no per-mode lines).
    bool quiet = false;
    bool noMp4 = false;
    std::optional<int> dofSamples;  ///< `--dof-samples`: overrides the path's dof_samples
    int crf = kDefaultCrf;          ///< compare.mp4's H.264 quality (`--crf`, as assemble's)
    /// `--clearance D`: measured once before the modes render (positions are the same in
    /// every mode), reported, and drawn on the map and the report page.
    std::optional<ClearanceCheckOptions> clearance;
    /// Side-by-side frames are wide: fewer thumbnails than `assemble`'s, each
    /// composed at kSheetPanelWidth per panel (image/comparison_sequence.h
    /// sets the width and columns).
    ContactSheetOptions sheetOptions = compareSheetOptions();

    static ContactSheetOptions compareSheetOptions() {
        ContactSheetOptions sheet;
        sheet.maxThumbnails = 24;
        return sheet;
    }
};

/// Parses mode names ("squad", "euler", ...); Error(BadInput) listing the
/// allowed names for an unknown one, and for duplicates or fewer than two.
std::vector<OrientationMode> parseCompareModes(const std::vector<std::string>& names);

/// The naming of every frame file compare writes or reads (each mode's
/// frames, side_by_side/, heatmaps/) for a path of `frameCount` frames:
/// render's rule, the width of the last frame number and at least 4 digits.
inline FrameNaming compareFrameNaming(int frameCount) {
    return FrameNaming::forFrames(frameCount);
}

/// OUTDIR for `options` (the default when options.outDir is empty).
std::filesystem::path compareOutDir(const CompareOptions& options);

/// Runs the comparison: the report (always), then, unless noRender, one
/// render per mode through `render`, the side-by-side sequence and its GIF,
/// MP4 and contact sheet. Prints the summary table last. Returns the exit
/// code: Ok; FramesFailed (3) when a mode's frames failed (the report is
/// written, the sequence is not); Interrupted (130); IoError (5) when ffmpeg
/// failed. A missing ffmpeg is a warning.
int runCompare(const CompareOptions& options, const ModeRenderer& render, std::ostream& out,
               std::ostream& err);

}  // namespace flypath
