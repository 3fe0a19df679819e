#pragma once
/// `flypath check --clearance D` (docs/clearance.md): the distance from the camera to the
/// scene's surfaces at every frame and between frames, measured by the scene's renderer.

#include <filesystem>
#include <iosfwd>
#include <optional>
#include <string>

#include "path/camera_path.h"
#include "path/clearance.h"
#include "render/renderer.h"

namespace flypath {

struct ClearanceCheckOptions {
    double limit = 0.0;             ///< D, scene units
    int steps = 4;                  ///< `--clearance-steps K`: points between consecutive frames
    std::filesystem::path csvFile;  ///< `--clearance-csv FILE`: every point's distance
    std::string povray = "povray";
    std::string blender = "blender";
    /// `--renderer`: for a path whose scene names both (default: chooseRenderer's choice).
    std::optional<Renderer> renderer;
    bool verbose = false;
};

/// Probes `path` through its scene's renderer (POV-Ray or Blender, chooseRenderer):
/// every point's distance. Throws Error for a scene it cannot probe (BadInput: no scene,
/// no `flypath_geometry`, a .blend Blender cannot open), a missing povray or Blender
/// (ToolMissing), a failed renderer (IoError) or a signal (Interrupted).
ClearanceCurve measureClearance(const CameraPath& path, const ClearanceCheckOptions& options,
                                std::ostream& err);

/// Prints `curve`'s runs below its limit and the summary line to `out`, and writes the CSV
/// when `options.csvFile` names one (Error(IoError) when it cannot). Returns 0 when every
/// point is clear, 1 (Warnings) when some are not.
int reportClearance(const CameraPath& path, const ClearanceCurve& curve,
                    const ClearanceCheckOptions& options, std::ostream& out);

/// The CSV `render --clearance` and `compare --clearance` write into their report folder
/// (clearanceCsv's columns), beside motion.csv.
inline constexpr const char* kClearanceCsvFile = "clearance.csv";

/// `render --clearance` and `compare --clearance`, before their frames: measureClearance,
/// reportClearance on `out` (a point below the limit is reported, the render goes on),
/// and the CSV written to `reportDir`/kClearanceCsvFile (created) as well as to
/// options.csvFile when it names one. Throws as measureClearance does, and Error(IoError)
/// for a CSV it cannot write.
ClearanceCurve clearanceBeforeRender(const CameraPath& path, const ClearanceCheckOptions& options,
                                     const std::filesystem::path& reportDir, std::ostream& out,
                                     std::ostream& err);

/// `check --clearance`: measureClearance, then reportClearance. Returns 0 or 1 as
/// reportClearance does; throws as measureClearance does, and Error(IoError) for the CSV.
int checkClearance(const CameraPath& path, const ClearanceCheckOptions& options, std::ostream& out,
                   std::ostream& err);

}  // namespace flypath
