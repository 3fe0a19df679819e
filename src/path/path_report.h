#pragma once
/// Per-segment motion figures of a path under every orientation mode: what
/// `flypath check` prints.

#include <iosfwd>
#include <optional>
#include <vector>

#include "path/camera_path.h"

namespace flypath {

struct SegmentReport {
    std::size_t fromKey = 0;       ///< the segment runs from this key to the next
    double start = 0.0;            ///< seconds, when the segment begins
    double duration = 0.0;         ///< seconds (after any `speed: constant`)
    double length = 0.0;           ///< scene units along the position curve
    double rotationDegrees = 0.0;  ///< shortest-arc angle between the two keys
    /// Peak angular speed in degrees per second, one per PathReport::modes.
    std::vector<double> peakDegreesPerSecond;
    /// Under `follow` with a bank: the bank of largest size in the segment, degrees.
    double peakBankDegrees = 0.0;
};

struct PathReport {
    /// Every mode of allOrientationModes(), look-at only when every key has look_at,
    /// spline only when it has a solution for the keys (splineSolvable), none of them
    /// when a key has no orientation; follow when it is the file's mode.
    std::vector<OrientationMode> modes;
    /// The modes left out for want of a solution (spline), said under the table.
    std::vector<OrientationMode> unsolvable;
    std::vector<SegmentReport> segments;
    double duration = 0.0;
    double length = 0.0;
    int frames = 0;
    bool showsBank = false;              ///< a "bank deg" column (follow with a bank)
    double shakeDegreesPerSecond = 0.0;  ///< the RMS angular speed `shake:` adds
};

/// Samples each segment at `samplesPerSegment` + 1 evenly spaced times under every
/// mode, its two key ends included (one-sided, from inside the segment), then
/// takes a few parabolic steps around the fastest. By default 8 samples, or 256
/// under `speed: constant`, whose arc-length pacing makes narrow peaks
/// (docs/benchmarks.md, "Path scale", compares both with dense sampling). The
/// path must be valid.
PathReport buildPathReport(const CameraPath& path,
                           std::optional<int> samplesPerSegment = std::nullopt);

/// The widest line of check's default table.
constexpr std::size_t kCheckTableColumns = 100;

/// A fixed-width table: one row per segment, the file's own mode marked `*`.
/// By default at most kCheckTableColumns wide: the mode columns that do not
/// fit (the file's own always does) are left out and named under the table;
/// `wide` shows every mode in the original 13-column layout.
void printPathReport(std::ostream& out, const CameraPath& path, const PathReport& report,
                     bool wide = false);

}  // namespace flypath
