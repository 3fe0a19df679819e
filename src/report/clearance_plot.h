#pragma once
/// The clearance curve (`flypath check --plot` with `--clearance`, docs/clearance.md):
/// the camera's distance to the nearest surface over time at every probed point, the
/// limit D as a dashed line, the points inside an object on the time axis in red, and
/// the key times marked.

#include <vector>

#include "image/plot.h"
#include "path/clearance.h"

namespace flypath {

/// Distances above this many times D are drawn at it (the axis says so): a point with
/// nothing near it would flatten the part of the curve that matters.
constexpr double kClearancePlotCeiling = 10.0;

/// The plot of `curve`: curve 0 the distance (curveColour(0)), curve 1 the limit (black,
/// dashed), curve 2 the points inside an object (curveColour(3), red) when there are any.
/// Points where no ray met a surface break the distance's line.
PlotSpec clearancePlot(const ClearanceCurve& curve, const std::vector<double>& keyTimes);

}  // namespace flypath
