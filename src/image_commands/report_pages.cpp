#include "image_commands/report_pages.h"

#include <sstream>

#include "commands/check_command.h"
#include "commands/clearance_check.h"
#include "core/atomic_file.h"
#include "core/error.h"
#include "image/comparison_sequence.h"
#include "image_commands/assemble_command.h"
#include "image_commands/compare_command.h"
#include "path/sampling.h"
#include "render/output_layout.h"
#include "report/path_motion.h"
#include "report/report_page.h"

namespace flypath {

namespace fs = std::filesystem;

namespace {

/// What both pages show: the path, its check, the frames and the motion.
ReportPage commonPage(const CameraPath& path, const MotionReport& report,
                      const std::vector<ModeSummary>& summary, const FrameNaming& naming) {
    ReportPage page;
    page.pathFileName = path.file.filename().string();
    page.pathText = readWholeFile(path.file);
    // The page scrolls sideways: every mode's column.
    CheckOptions checkOptions;
    checkOptions.pathFile = path.file;
    checkOptions.wide = true;
    std::ostringstream check;
    runCheck(checkOptions, check, check);
    page.checkText = check.str();
    page.fps = path.fps;
    page.startTime = report.times.front();
    page.width = path.width;
    page.height = path.height;
    page.frames = report.frames;
    for (int frame : report.frames)
        page.frameFiles.push_back(OutputLayout({}, naming).image(frame).filename().string());
    page.keyTimes = report.keyTimes;
    for (const Keyframe& key : path.keys)
        page.keyPositions.push_back(key.position);
    for (const ModeMotion& motion : report.modes) {
        const OrientationMode mode = *orientationModeNames().parse(motion.name);
        ReportPageMode shown;
        shown.name = motion.name;
        page.modeBanks.push_back(motion.bank);
        const std::vector<Pose> poses = sampleTrack(path, mode);
        for (const Pose& pose : poses)
            shown.forward.push_back(rotate(pose.orientation, Vec3(0.0, 0.0, 1.0)));
        if (page.positions.empty()) {
            for (const Pose& pose : poses)
                page.positions.push_back(pose.position);
        }
        page.modes.push_back(std::move(shown));
    }
    page.summary = summary;
    return page;
}

/// The clearance curve and its CSV's link, when a clearance check ran.
void addClearance(ReportPage& page, const ClearanceCurve* clearance, const fs::path& pageDir,
                  const fs::path& csv) {
    if (clearance == nullptr)
        return;
    page.clearance = *clearance;
    page.links.push_back({csv.filename().string(), relativeUrl(pageDir, csv, false)});
}

/// A header link to `file` when it exists.
void linkIfPresent(ReportPage& page, const fs::path& pageDir, const fs::path& file) {
    if (fs::exists(file))
        page.links.push_back({file.filename().string(), relativeUrl(pageDir, file, false)});
}

}  // namespace

fs::path writeComparePage(const CameraPath& path, const MotionReport& report,
                          const std::vector<ModeSummary>& summary, const fs::path& outDir,
                          bool rendered, const ClearanceCurve* clearance) {
    const fs::path reportDir = outDir / CompareFiles::reportDir;
    // Each mode's folder, side_by_side/ and heatmaps/ are named alike.
    const FrameNaming naming = compareFrameNaming(static_cast<int>(report.frames.size()));
    ReportPage page = commonPage(path, report, summary, naming);
    std::string names;
    for (const ReportPageMode& m : page.modes)
        names += (names.empty() ? "" : ", ") + m.name;
    page.title = "flypath compare: " + page.pathFileName + " (" + names + ")";
    page.motionCsv = readWholeFile(reportDir / ReportFiles::motionCsv);
    page.rendered = rendered;
    page.notRenderedNote =
        "Frames not rendered (flypath compare --no-render, or frames failed): curves, map and "
        "tables only.";
    for (std::size_t i = 0; i < page.modes.size(); ++i) {
        ReportPageMode& m = page.modes[i];
        m.framesUrl = relativeUrl(reportDir, OutputLayout(outDir / m.name).framesDir(), true);
        if (i > 0) {
            m.heatmapUrl =
                relativeUrl(reportDir, outDir / CompareFiles::heatmapsDir / m.name, true);
            m.heatmapLabel = heatmapLabel(m.name, page.modes.front().name);
        }
    }
    if (rendered) {
        // A frame is shown when every mode's frame and heat map is there (a
        // selection of frames renders only those).
        std::vector<int> complete;
        for (std::size_t i = 0; i < page.frames.size(); ++i) {
            bool there = true;
            for (std::size_t m = 0; m < page.modes.size() && there; ++m) {
                const std::string& name = page.modes[m].name;
                there = fs::exists(OutputLayout(outDir / name).framesDir() / page.frameFiles[i]) &&
                        (m == 0 || fs::exists(outDir / CompareFiles::heatmapsDir / name /
                                              page.frameFiles[i]));
            }
            if (there)
                complete.push_back(page.frames[i]);
        }
        if (complete.size() < page.frames.size())
            page.renderedFrames = std::move(complete);
    }
    for (const char* file : {CompareFiles::mp4, CompareFiles::gif, CompareFiles::sheet})
        linkIfPresent(page, reportDir, outDir / file);
    for (const char* file : {ReportFiles::pathMap, ReportFiles::motionCsv, ReportFiles::summaryCsv,
                             CompareFiles::imageDifferenceCsv})
        linkIfPresent(page, reportDir, reportDir / file);
    addClearance(page, clearance, reportDir, reportDir / kClearanceCsvFile);
    const fs::path pageFile = reportDir / ReportPageFiles::page;
    writeReportPage(page, pageFile, reportDir);
    return pageFile;
}

fs::path writeRenderPage(const CameraPath& path, OrientationMode mode, const OutputLayout& layout,
                         const ClearanceCurve* clearance) {
    const fs::path& outDir = layout.root();
    const MotionReport report = measurePathMotion(path, {mode});
    std::error_code ec;
    fs::create_directories(layout.reportDir(), ec);
    if (ec) {
        throw Error(ExitCode::IoError,
                    "cannot create " + layout.reportDir().string() + ": " + ec.message());
    }
    writeMotionCsv(report, layout.reportDir() / ReportFiles::motionCsv);
    ReportPage page = commonPage(path, report, summarize(report), layout.naming());
    page.title = "flypath render: " + page.pathFileName + " (" + std::string(toString(mode)) + ")";
    page.motionCsv = readWholeFile(layout.reportDir() / ReportFiles::motionCsv);
    page.modes.front().framesUrl = relativeUrl(outDir, layout.framesDir(), true);
    std::vector<int> onDisk;
    for (int frame : page.frames) {
        if (fs::exists(layout.image(frame)))
            onDisk.push_back(frame);
    }
    page.renderedFrames = std::move(onDisk);
    for (const char* file : {AssembleFiles::mp4, AssembleFiles::gif, AssembleFiles::sheet})
        linkIfPresent(page, outDir, outDir / file);
    linkIfPresent(page, outDir, layout.reportDir() / ReportFiles::motionCsv);
    addClearance(page, clearance, outDir, layout.reportDir() / kClearanceCsvFile);
    writeReportPage(page, layout.reportPage(), layout.reportDir());
    return layout.reportPage();
}

}  // namespace flypath
