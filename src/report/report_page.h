#pragma once
/// The HTML report page of `flypath compare` (OUTDIR/report/index.html) and
/// `flypath render` (OUTDIR/index.html): one page that works from file://
/// without network. It shows the current frame of each mode (and the heat
/// maps) as <img> elements whose src names the frame file, a frame slider with
/// play/pause at the path's fps, the angular-speed and deviation curves drawn
/// from motion.csv with a cursor at the current frame, a top-down map of the
/// path with the camera, the summary table, the path file and `check`'s
/// output. `#frame=24&modes=squad,euler` selects the frame and the modes.
///
/// The page's HTML, script and style are source files (src/report/page/),
/// embedded into the library at build time, so an installed flypath needs no
/// data folder. The data goes into report-data.js: a JSON object passed to
/// flypathReport(), because Chromium refuses fetch() of file:// URLs but
/// runs a <script src> from the same folder.

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "path/clearance.h"
#include "report/motion_report.h"
#include "rotation/quaternion.h"

namespace flypath {

/// The fixed names of the page's files.
struct ReportPageFiles {
    static constexpr const char* page = "index.html";
    static constexpr const char* script = "report.js";
    static constexpr const char* style = "report.css";
    static constexpr const char* data = "report-data.js";
};

/// One orientation mode on the page.
struct ReportPageMode {
    std::string name;
    /// Folder of its frame files relative to the page (`../squad/frames/`).
    std::string framesUrl;
    /// Folder of its heat maps against the first mode, relative to the page;
    /// empty: none (the first mode, a render).
    std::string heatmapUrl;
    std::string heatmapLabel;   ///< `|euler - squad|`
    std::vector<Vec3> forward;  ///< per frame: the camera's view direction (world)
};

/// A link in the page's header.
struct ReportLink {
    std::string label;
    std::string href;  ///< relative to the page
};

/// Everything the page shows, as plain values.
struct ReportPage {
    std::string title;
    std::string pathFileName;  ///< shown above the path file's text
    std::string pathText;      ///< the path file as written
    std::string checkText;     ///< `flypath check`'s output for it
    double fps = 24.0;
    double startTime = 0.0;  ///< time of frame 0
    int width = 320, height = 240;
    std::vector<int> frames;              ///< the path's frames, in order
    std::vector<std::string> frameFiles;  ///< each frame's file name in a frames folder
    bool rendered = true;                 ///< false: no frames to show (`--no-render`)
    std::string notRenderedNote;          ///< shown instead of the frames when not rendered
    std::optional<std::vector<int>> renderedFrames;  ///< the frames on disk; unset: all
    std::vector<double> keyTimes;
    std::vector<Vec3> keyPositions;
    std::vector<Vec3> positions;        ///< per frame: the camera (the same for every mode)
    std::vector<ReportPageMode> modes;  ///< modes[0] is the reference
    /// Per entry of `modes` (or fewer): its bank per frame in degrees, + towards the
    /// camera's right; empty for the modes that do not bank (all but follow).
    std::vector<std::vector<double>> modeBanks;
    std::vector<ModeSummary> summary;
    std::string motionCsv;  ///< the text of motion.csv (writeMotionCsv)
    std::vector<ReportLink> links;
    /// The clearance check render or compare ran (`--clearance`), drawn as a curve.
    std::optional<ClearanceCurve> clearance;
};

/// The page's data as a JSON text (what report-data.js hands to the page).
std::string reportPageJson(const ReportPage& page);

/// Writes `pageFile` (index.html) and, in `assetsDir`, report.js, report.css
/// and report-data.js; `assetsDir` is pageFile's folder or one below it.
/// Throws Error(IoError) naming a file that cannot be written.
void writeReportPage(const ReportPage& page, const std::filesystem::path& pageFile,
                     const std::filesystem::path& assetsDir);

/// `to` relative to the folder `from`, with '/' separators and a trailing '/'
/// for folders (`../squad/frames/`): how the page names files.
std::string relativeUrl(const std::filesystem::path& from, const std::filesystem::path& to,
                        bool folder);

/// The page's source files as embedded at build time (src/report/page/).
std::string_view reportPageHtml();
std::string_view reportPageScript();
std::string_view reportPageStyle();

}  // namespace flypath
