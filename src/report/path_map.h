#pragma once
/// A top-down map of a camera path: x to the right (east), z up (north), seen
/// from above (POV-Ray's frame is left-handed, so this view is not mirrored).
/// The camera's positions as a line, each orientation mode's view direction
/// (the forward axis projected on the x-z plane, so a camera looking straight
/// down draws a dot) as a tick every few frames in the mode's colour, and the
/// keys marked and numbered. `flypath check --plot` and `flypath compare`
/// write it; it needs no rendering.

#include <filesystem>
#include <vector>

#include "image/plot.h"
#include "path/camera_path.h"
#include "path/clearance.h"

namespace flypath {

/// About this many view ticks per mode along the path.
constexpr int kMapTicksPerMode = 40;
/// A tick's length for a level view, as a share of the larger side of the
/// positions' bounding box (at least 2 units, for a camera that stays put).
constexpr double kMapTickLength = 0.05;

/// The map as a plot (equal aspect; curve 0 the positions, one segment set
/// per mode in modes' order, one point per key labelled with its index; keys
/// at one place share a point, "0/8"). With a clearance check's `clearance`, a
/// last segment set in red along the path where it comes closer than the limit
/// (or runs inside an object).
PlotSpec pathMapPlot(const CameraPath& path, const std::vector<OrientationMode>& modes,
                     const ClearanceCurve* clearance = nullptr);

/// Renders pathMapPlot and writes it (PNG by extension), atomically, creating
/// its folder; Error(IoError) when it cannot. With `clearance`, the clearance
/// curve (report/clearance_plot.h) is drawn below the map in the same image.
void writePathMap(const CameraPath& path, const std::vector<OrientationMode>& modes,
                  const std::filesystem::path& file, const ClearanceCurve* clearance = nullptr);

}  // namespace flypath
