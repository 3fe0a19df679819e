#pragma once
/// The side-by-side sequence of `flypath compare`: for every frame, one
/// labelled panel per mode and a difference heat map of each further mode
/// against the first, written as numbered frames and assembled (GIF, MP4,
/// contact sheet) in the same pass.

#include <filesystem>
#include <ostream>
#include <string>
#include <vector>

#include "image/image_compare.h"
#include "image/sequence_assembler.h"

namespace flypath {

/// One rendered mode: its name and the folder of its frame_NNNN.png files.
struct ComparedMode {
    std::string name;
    std::filesystem::path framesDir;
    /// Degrees from the first mode's orientation at each frame of the
    /// sequence (in the order of `frames`), shown in the panel's caption;
    /// empty: none shown.
    std::vector<double> deviationDegrees;
};

/// Width of each panel on compare_sheet.png: wide enough for the captions,
/// which are drawn at this size (not drawn large and scaled down).
constexpr int kSheetPanelWidth = 160;

/// The image difference of one mode against the first, at one frame.
struct FrameComparison {
    int frame = 0;
    std::string mode;
    ImageDifference difference;
};

struct ComparisonResult {
    SequenceResult sequence;
    std::vector<FrameComparison> differences;  ///< frame-major, modes 1.. in order
};

/// The label of the heat map of `mode` against `reference`: "|euler - squad|".
std::string heatmapLabel(const std::string& mode, const std::string& reference);
/// A panel's second caption line: "reference" for the first mode, else
/// "30.00 deg from squad".
std::string deviationCaption(double degrees, const std::string& reference, bool isReference);

/// The heat maps' gain (image/heatmap.h): they saturate at a difference of 1/gain.
constexpr float kHeatmapGain = 2.0f;

/// Composes frames `frames` (each must exist for every mode, all the same
/// size, named by `naming` in each mode's folder) into
/// `sideBySideDir/frame_NNNN.png`, named by `naming` (stale frames with other
/// numbers are removed), and feeds them to the outputs: the GIF through
/// ffmpeg from those files when it is installed, as assemble's (else
/// OpenImageIO's writer). `times[i]` is frames[i]'s time,
/// shown in the caption. At least two modes. Each mode's caption names it and
/// its deviation from the first; each heat map has a colour bar. The contact
/// sheet is composed again from panels kSheetPanelWidth wide, so that its
/// captions read at the same size.
/// With `heatmapsDir`, each heat map is also written on its own, as
/// heatmapsDir/<mode>/frame_NNNN.png (for the report page).
ComparisonResult writeComparisonSequence(const std::vector<ComparedMode>& modes,
                                         const std::vector<int>& frames,
                                         const std::vector<double>& times,
                                         const std::filesystem::path& sideBySideDir,
                                         const FrameNaming& naming, const SequenceOutputs& outputs,
                                         std::ostream& warnings,
                                         const std::filesystem::path& heatmapsDir = {});

/// `frame,mode,reference,mean_abs_difference,max_abs_difference,fraction_pixels_differing`
/// (channel values 0..1; a pixel differs when a channel is off by more than 1/255).
void writeDifferenceCsv(const ComparisonResult& result, const std::string& reference,
                        const std::filesystem::path& file);

}  // namespace flypath
