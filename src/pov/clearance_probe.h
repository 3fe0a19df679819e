#pragma once
/// The POV-Ray side of `check --clearance` (docs/clearance.md): a probe scene that includes
/// the path's scene as a frame scene does and measures, with `trace()` and `inside()` on the
/// scene's declared `flypath_geometry`, the distance from each probe point to the nearest
/// surface; `#debug` lines carry the results back.

#include <filesystem>
#include <string>
#include <vector>

#include "path/clearance.h"
#include "path/clearance_fan.h"

namespace flypath {

/// How the probe scene gets its time.
enum class ProbeTiming {
    /// One parse measures every point: the scene does not depend on time.
    Static,
    /// POV-Ray's animation loop over the points (`+KFI`/`+KFF`, `+KI`/`+KF`): `clock` and
    /// `flypath_time` are each point's time, so animated objects are where they will be.
    Animated,
};

/// The probe scene for the consecutive `points` (at least 2 under Animated, evenly spaced
/// in time). `sceneInclude` is the scene's name as its library path resolves it; `t0` and
/// `fps` give `flypath_frame` (fractional between frames).
std::string clearanceProbeText(const std::vector<ClearancePoint>& points,
                               const std::string& sceneInclude, ProbeTiming timing, double t0,
                               double fps);

/// The text of one probe result line: "flypath_clearance INDEX DISTANCE INSIDE", DISTANCE
/// `inf` when no ray met a surface.
inline constexpr const char* kProbeLinePrefix = "flypath_clearance ";

struct ProbeResult {
    std::size_t index = 0;
    double distance = 0.0;  ///< infinite: no surface met
    bool inside = false;
};

/// The probe lines of a POV-Ray log, in the order they appear.
std::vector<ProbeResult> parseProbeResults(const std::string& log);

/// The message POV-Ray's log carries when the scene declares no `flypath_geometry`.
inline constexpr const char* kNoGeometryMarker = "flypath_clearance: no flypath_geometry";

/// True when a scene's files (the scene and what it includes, pov/scene_dependencies.h)
/// use time: `clock`, `clock_delta`, `frame_number`, `flypath_time`, or `flypath_frame`
/// other than in `#ifdef`/`#ifndef`. Comments and strings are skipped.
bool sceneUsesTime(const std::vector<std::filesystem::path>& files);

}  // namespace flypath
