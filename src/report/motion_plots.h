#pragma once
/// The report's plots: one PNG per quantity, one curve per mode, key times
/// marked.

#include <filesystem>

#include "image/plot.h"
#include "report/motion_report.h"

namespace flypath {

enum class MotionQuantity { AngularSpeed, AngularAcceleration, Deviation };

/// The plot of one quantity: title, axis labels, a curve per mode (colour i
/// for mode i), the key times as markers.
PlotSpec motionPlot(const MotionReport& report, MotionQuantity quantity);

/// Writes angular_speed.png, angular_acceleration.png and deviation.png.
void writeMotionPlots(const MotionReport& report, const std::filesystem::path& dir);

}  // namespace flypath
