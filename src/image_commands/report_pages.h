#pragma once
/// The HTML report pages (report/report_page.h) of `flypath compare` and
/// `flypath render`: what each command's page shows, gathered from the path,
/// its motion report and the files in OUTDIR.

#include <filesystem>
#include <vector>

#include "path/camera_path.h"
#include "path/clearance.h"
#include "render/output_layout.h"
#include "report/motion_report.h"

namespace flypath {

/// `flypath compare`: OUTDIR/report/index.html, beside the motion report in
/// OUTDIR/report. `rendered`: the modes' frames and heat maps
/// (CompareFiles::heatmapsDir) were rendered, and the page shows the frames
/// for which all are on disk; otherwise it shows the curves, map and tables
/// only. With `clearance` (compare --clearance), its curve and clearance.csv are on the
/// page. Returns the page's file.
std::filesystem::path writeComparePage(const CameraPath& path, const MotionReport& report,
                                       const std::vector<ModeSummary>& summary,
                                       const std::filesystem::path& outDir, bool rendered,
                                       const ClearanceCurve* clearance = nullptr);

/// `flypath render`: OUTDIR/index.html (OUTDIR is layout's root), its data
/// (motion.csv of `mode` among it) in OUTDIR/report/; shows the frames found in
/// OUTDIR/frames under layout's naming; with `clearance` (render --clearance), its curve
/// and clearance.csv. Returns the page's file.
std::filesystem::path writeRenderPage(const CameraPath& path, OrientationMode mode,
                                      const OutputLayout& layout,
                                      const ClearanceCurve* clearance = nullptr);

}  // namespace flypath
