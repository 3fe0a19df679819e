#pragma once
/// Clearance of a path against a scene (`flypath check --clearance D`, docs/clearance.md):
/// the points where the camera is probed, and the runs of frames that come closer to a
/// surface than D. The distances themselves come from the scene's renderer
/// (render/povray/povray_clearance.h).

#include <cstddef>
#include <iosfwd>
#include <string>
#include <vector>

#include "path/camera_path.h"

namespace flypath {

/// One place the camera is probed: every frame, and `steps` evenly between consecutive
/// frames.
struct ClearancePoint {
    std::size_t index = 0;  ///< in the run's order, from 0
    double time = 0.0;      ///< seconds
    double frame = 0.0;     ///< (time - t0) * fps: whole at frames, fractional between
    Vec3 position{0.0};
};

/// What the renderer found at one point.
struct ClearanceSample {
    ClearancePoint point;
    /// The nearest surface found, in scene units; infinite when no probe ray met any.
    double distance = 0.0;
    bool inside = false;  ///< the point is inside a solid object
    /// The object of the nearest surface, exactly as the scene names it (any bytes); empty
    /// when the renderer cannot say (POV-Ray).
    std::string object;
};

/// A clearance check's outcome, as its report, CSV, plot and the report page show it.
struct ClearanceCurve {
    double limit = 0.0;                    ///< D, scene units
    int steps = 0;                         ///< points between consecutive frames
    std::vector<ClearanceSample> samples;  ///< in point order
};

/// Points at frames 0 .. N-1 and `steps` between each two, under the path's own
/// orientation mode (positions do not depend on it, the speed rule does).
std::vector<ClearancePoint> clearancePoints(const CameraPath& path, int steps);

/// `points` as `count` consecutive runs, as even as can be (at least 1, at most one per
/// point), one per renderer process.
std::vector<std::vector<ClearancePoint>> splitClearancePoints(
    const std::vector<ClearancePoint>& points, std::size_t count);

/// A sample per point, its measurements still to be filled in.
std::vector<ClearanceSample> unmeasuredSamples(const std::vector<ClearancePoint>& points);

/// A run of consecutive points below the clearance (or inside an object).
struct ClearanceRun {
    std::size_t first = 0, last = 0;        ///< points, inclusive
    std::size_t nearest = 0;                ///< the point of the smallest distance
    bool inside = false;                    ///< some point of the run is inside an object
    int firstFrame = 0, lastFrame = 0;      ///< the frames the run touches
    std::size_t firstKey = 0, lastKey = 0;  ///< the keys of the segments it crosses
};

/// The runs of `samples` (in point order) closer than `limit` or inside an object.
std::vector<ClearanceRun> clearanceRuns(const CameraPath& path,
                                        const std::vector<ClearanceSample>& samples, double limit);

/// The report's lines: one per run (frames, times, the smallest distance or "inside an
/// object", the nearest object's name where the renderer knows it, the keys to move with
/// FILE:LINE), then a summary line.
void printClearanceReport(std::ostream& out, const CameraPath& path,
                          const std::vector<ClearanceSample>& samples,
                          const std::vector<ClearanceRun>& runs, double limit, int steps);

/// `frame,time,distance,inside` per point (frame fractional between frames, distance
/// `inf` where no ray met a surface), numbers with 17 significant digits.
std::string clearanceCsv(const std::vector<ClearanceSample>& samples);

}  // namespace flypath
