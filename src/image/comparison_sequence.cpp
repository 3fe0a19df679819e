#include "image/comparison_sequence.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <set>
#include <sstream>
#include <system_error>

#include <OpenImageIO/imagebufalgo.h>

#include "core/error.h"
#include "core/number_format.h"
#include "image/contact_sheet.h"
#include "image/frame_sequence.h"
#include "image/heatmap.h"
#include "image/side_by_side.h"

namespace flypath {

namespace fs = std::filesystem;

std::string heatmapLabel(const std::string& mode, const std::string& reference) {
    return "|" + mode + " - " + reference + "|";
}

std::string deviationCaption(double degrees, const std::string& reference, bool isReference) {
    if (isReference)
        return "reference";
    return fixedNumber(degrees, 2) + " deg from " + reference;
}

namespace {

/// `image` scaled to `width` pixels wide (kept when it is not wider).
OIIO::ImageBuf scaledToWidth(const OIIO::ImageBuf& image, int width) {
    const OIIO::ImageSpec& spec = image.spec();
    if (spec.width <= width)
        return image;
    const int height =
        std::max(1, static_cast<int>(std::lround(double(width) * spec.height / spec.width)));
    return OIIO::ImageBufAlgo::resize(image, "", 0.0f,
                                      OIIO::ROI(0, width, 0, height, 0, 1, 0, spec.nchannels));
}

/// The sheet's layout for composed frames `width` wide: at their own size,
/// as many columns as fit about 1700 pixels (at most 4), without the sheet's
/// own labels (each frame's caption already names the frame and time).
ContactSheetOptions sheetLayout(ContactSheetOptions options, int width) {
    options.thumbnailWidth = width;
    options.labels = false;
    options.columns = std::clamp(1700 / std::max(1, width), 1, 4);
    return options;
}

/// The panels of one frame: each mode's image, then each further mode's heat map.
std::vector<Panel> framePanels(const std::vector<ComparedMode>& modes,
                               const std::vector<OIIO::ImageBuf>& images, std::size_t frameIndex) {
    std::vector<Panel> panels;
    for (std::size_t m = 0; m < modes.size(); ++m) {
        Panel panel{&images[m], modes[m].name, {}, std::nullopt};
        if (frameIndex < modes[m].deviationDegrees.size()) {
            panel.detail =
                deviationCaption(modes[m].deviationDegrees[frameIndex], modes[0].name, m == 0);
        }
        panels.push_back(panel);
    }
    for (std::size_t m = 1; m < modes.size(); ++m) {
        panels.push_back({&images[modes.size() + m - 1],
                          heatmapLabel(modes[m].name, modes[0].name),
                          {},
                          1.0 / kHeatmapGain});
    }
    return panels;
}

void removeStaleFrames(const fs::path& dir, const std::vector<int>& frames) {
    const std::set<int> keep(frames.begin(), frames.end());
    for (const FrameFile& f : scanFrames(dir)) {
        if (!keep.count(f.number)) {
            std::error_code ignored;
            fs::remove(f.file, ignored);
        }
    }
}

}  // namespace

ComparisonResult writeComparisonSequence(const std::vector<ComparedMode>& modes,
                                         const std::vector<int>& frames,
                                         const std::vector<double>& times,
                                         const fs::path& sideBySideDir, const FrameNaming& naming,
                                         const SequenceOutputs& outputs, std::ostream& warnings,
                                         const fs::path& heatmapsDir) {
    if (modes.size() < 2)
        throw Error(ExitCode::BadInput, "a comparison needs two modes or more");
    if (frames.empty() || frames.size() != times.size()) {
        throw Error(ExitCode::BadInput, "a comparison needs one time per frame");
    }
    std::error_code ec;
    fs::create_directories(sideBySideDir, ec);
    if (ec) {
        throw Error(ExitCode::IoError,
                    "cannot create " + sideBySideDir.string() + ": " + ec.message());
    }
    removeStaleFrames(sideBySideDir, frames);
    if (!heatmapsDir.empty()) {
        for (std::size_t m = 1; m < modes.size(); ++m) {
            fs::create_directories(heatmapsDir / modes[m].name, ec);
            if (ec) {
                throw Error(ExitCode::IoError, "cannot create " +
                                                   (heatmapsDir / modes[m].name).string() + ": " +
                                                   ec.message());
            }
            removeStaleFrames(heatmapsDir / modes[m].name, frames);
        }
    }

    const auto fileName = [&naming](int frame) { return naming.stem(frame) + ".png"; };
    ComparisonResult result;
    // The sheet is composed apart, from panels at kSheetPanelWidth.
    SequenceOutputs sequenceOutputs = outputs;
    sequenceOutputs.sheet.reset();
    std::optional<ContactSheet> sheet;
    SequenceAssembler assembler(sequenceOutputs, static_cast<int>(frames.size()), warnings);
    for (std::size_t i = 0; i < frames.size(); ++i) {
        const int frame = frames[i];
        std::vector<OIIO::ImageBuf> images;
        images.reserve(modes.size() * 2);
        for (const ComparedMode& m : modes) {
            const fs::path file = m.framesDir / fileName(frame);
            if (!fs::exists(file)) {
                throw Error(ExitCode::IoError, "frame " + std::to_string(frame) + " of " + m.name +
                                                   " is missing: " + file.string());
            }
            images.push_back(readRgbImage(file));
            const OIIO::ImageSpec& a = images.front().spec();
            const OIIO::ImageSpec& b = images.back().spec();
            if (a.width != b.width || a.height != b.height) {
                throw Error(ExitCode::BadInput, file.string() + " is " + std::to_string(b.width) +
                                                    "x" + std::to_string(b.height) + ", " +
                                                    modes.front().name + "'s frames are " +
                                                    std::to_string(a.width) + "x" +
                                                    std::to_string(a.height));
            }
        }
        for (std::size_t m = 1; m < modes.size(); ++m) {
            result.differences.push_back(
                {frame, modes[m].name, compareImages(images[0], images[m])});
            images.push_back(differenceHeatmap(images[0], images[m], kHeatmapGain));
            if (!heatmapsDir.empty()) {
                writeImageAtomically(images.back(), heatmapsDir / modes[m].name / fileName(frame));
            }
        }
        const std::string caption =
            "frame " + std::to_string(frame) + "  " + fixedNumber(times[i], 3) + " s";
        const OIIO::ImageBuf composed = composeSideBySide(framePanels(modes, images, i), caption);
        const fs::path composedFile = sideBySideDir / fileName(frame);
        writeImageAtomically(composed, composedFile);
        // With its file, ffmpeg writes the GIF (assemble's way) when it is installed.
        assembler.add(composed, frame, composedFile);

        if (!outputs.sheet)
            continue;
        std::vector<OIIO::ImageBuf> small;
        small.reserve(images.size());
        for (const OIIO::ImageBuf& image : images)
            small.push_back(scaledToWidth(image, kSheetPanelWidth));
        if (!sheet) {
            const OIIO::ImageBuf probe = composeSideBySide(framePanels(modes, small, i), caption);
            sheet.emplace(static_cast<int>(frames.size()), probe.spec().width, probe.spec().height,
                          sheetLayout(outputs.sheetOptions, probe.spec().width));
        }
        if (sheet->slotOf(static_cast<int>(i)) >= 0) {
            sheet->add(static_cast<int>(i),
                       composeSideBySide(framePanels(modes, small, i), caption), frame, times[i]);
        }
    }
    result.sequence = assembler.finish();
    if (sheet) {
        sheet->write(*outputs.sheet);
        result.sequence.sheetWritten = true;
    }
    return result;
}

void writeDifferenceCsv(const ComparisonResult& result, const std::string& reference,
                        const fs::path& file) {
    std::ostringstream csv;
    csv << "frame,mode,reference,mean_abs_difference,max_abs_difference,"
           "fraction_pixels_differing\n";
    for (const FrameComparison& c : result.differences) {
        csv << c.frame << ',' << c.mode << ',' << reference << ','
            << exactText(c.difference.meanError) << ',' << exactText(c.difference.maxError) << ','
            << exactText(c.difference.fractionDiffering) << '\n';
    }
    writeTextAtomically(file, csv.str());
}

}  // namespace flypath
