#pragma once
/// The report's plots: one PNG per quantity, one curve per mode, key times
/// marked.

#include <filesystem>

#include "image/plot.h"
#include "report/motion_report.h"

namespace flypath {

/// Bank: only the modes that bank (follow) have a curve.
enum class MotionQuantity { AngularSpeed, AngularAcceleration, Deviation, Bank };

/// The plot of one quantity: title, axis labels, a curve per mode (colour i
/// and dash pattern i for mode i: the first solid and thick, later ones
/// dashed and thinner, drawn over it), the key times as markers. A curve
/// equal to an earlier mode's within kCoincidentCurves of the plot's range is
/// named so in the legend: "slerp (same as squad)".
PlotSpec motionPlot(const MotionReport& report, MotionQuantity quantity);

/// Two curves closer than this share of the larger |value| (at least 1)
/// everywhere coincide on a plot.
constexpr double kCoincidentCurves = 1e-6;
PlotSpec motionPlot(const MotionReport& report, MotionQuantity quantity);

/// Writes angular_speed.png, angular_acceleration.png, deviation.png and, when a mode
/// banks, bank.png.
void writeMotionPlots(const MotionReport& report, const std::filesystem::path& dir);

}  // namespace flypath
