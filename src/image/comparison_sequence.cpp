#include "image/comparison_sequence.h"

#include <cstdio>
#include <iomanip>
#include <set>
#include <sstream>
#include <system_error>

#include "core/error.h"
#include "image/frame_sequence.h"
#include "image/heatmap.h"
#include "image/side_by_side.h"

namespace flypath {

namespace fs = std::filesystem;

std::string heatmapLabel(const std::string& mode, const std::string& reference) {
    return "|" + mode + " - " + reference + "|";
}

namespace {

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
                                         const fs::path& sideBySideDir,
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

    ComparisonResult result;
    SequenceAssembler assembler(outputs, static_cast<int>(frames.size()), warnings);
    for (std::size_t i = 0; i < frames.size(); ++i) {
        const int frame = frames[i];
        std::vector<OIIO::ImageBuf> images;
        images.reserve(modes.size() * 2);
        for (const ComparedMode& m : modes) {
            const fs::path file = m.framesDir / frameFileName(frame);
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
        std::vector<Panel> panels;
        for (std::size_t m = 0; m < modes.size(); ++m)
            panels.push_back({&images[m], modes[m].name});
        for (std::size_t m = 1; m < modes.size(); ++m) {
            result.differences.push_back(
                {frame, modes[m].name, compareImages(images[0], images[m])});
            images.push_back(differenceHeatmap(images[0], images[m]));
            if (!heatmapsDir.empty()) {
                writeImageAtomically(images.back(),
                                     heatmapsDir / modes[m].name / frameFileName(frame));
            }
        }
        for (std::size_t m = 1; m < modes.size(); ++m) {
            panels.push_back(
                {&images[modes.size() + m - 1], heatmapLabel(modes[m].name, modes[0].name)});
        }
        char caption[64];
        std::snprintf(caption, sizeof caption, "frame %d  %.3f s", frame, times[i]);
        const OIIO::ImageBuf composed = composeSideBySide(panels, caption);
        writeImageAtomically(composed, sideBySideDir / frameFileName(frame));
        assembler.add(composed, frame);
    }
    result.sequence = assembler.finish();
    return result;
}

void writeDifferenceCsv(const ComparisonResult& result, const std::string& reference,
                        const fs::path& file) {
    std::ostringstream csv;
    csv << std::setprecision(17);
    csv << "frame,mode,reference,mean_abs_difference,max_abs_difference,"
           "fraction_pixels_differing\n";
    for (const FrameComparison& c : result.differences) {
        csv << c.frame << ',' << c.mode << ',' << reference << ',' << c.difference.meanError << ','
            << c.difference.maxError << ',' << c.difference.fractionDiffering << '\n';
    }
    writeTextAtomically(file, csv.str());
}

}  // namespace flypath
