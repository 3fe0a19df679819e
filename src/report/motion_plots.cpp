#include "report/motion_plots.h"

#include <algorithm>
#include <cmath>

namespace flypath {

namespace {

/// Dash lengths (pixels) of curves 1, 2, ...; curve 0 is solid.
int curveDash(std::size_t index) {
    static const int dashes[] = {9, 4, 14, 6, 2};
    return index == 0 ? 0 : dashes[(index - 1) % (sizeof dashes / sizeof dashes[0])];
}

bool coincide(const std::vector<double>& a, const std::vector<double>& b) {
    if (a.size() != b.size())
        return false;
    double scale = 1.0;
    for (std::size_t i = 0; i < a.size(); ++i)
        scale = std::max({scale, std::abs(a[i]), std::abs(b[i])});
    for (std::size_t i = 0; i < a.size(); ++i) {
        if (!(std::abs(a[i] - b[i]) <= kCoincidentCurves * scale))
            return false;
    }
    return true;
}

}  // namespace

PlotSpec motionPlot(const MotionReport& report, MotionQuantity quantity) {
    PlotSpec spec;
    spec.xLabel = "time (s)";
    const std::string reference = report.modes.empty() ? std::string() : report.modes[0].name;
    switch (quantity) {
        case MotionQuantity::AngularSpeed:
            spec.title = "Angular speed";
            spec.yLabel = "angular speed (deg/s)";
            break;
        case MotionQuantity::AngularAcceleration:
            spec.title = "Angular acceleration";
            spec.yLabel = "angular acceleration (deg/s^2)";
            break;
        case MotionQuantity::Deviation:
            spec.title = "Deviation from " + reference;
            spec.yLabel = "angle to " + reference + " (deg)";
            break;
        case MotionQuantity::Bank:
            spec.title = "Bank";
            spec.yLabel = "bank, + to the camera's right (deg)";
            break;
    }
    spec.markers = report.keyTimes;
    for (std::size_t m = 0; m < report.modes.size(); ++m) {
        const ModeMotion& mode = report.modes[m];
        if (quantity == MotionQuantity::Bank && mode.bank.empty())
            continue;
        PlotCurve curve;
        curve.name = mode.name;
        curve.colour = curveColour(static_cast<int>(m));
        curve.x = report.times;
        curve.y = quantity == MotionQuantity::AngularSpeed          ? mode.angularSpeed
                  : quantity == MotionQuantity::AngularAcceleration ? mode.angularAcceleration
                  : quantity == MotionQuantity::Bank                ? mode.bank
                                                                    : mode.deviation;
        curve.dash = curveDash(m);
        curve.thickness = m == 0 ? 4 : 2;
        for (std::size_t k = 0; k < m && k < spec.curves.size(); ++k) {
            if (coincide(curve.y, spec.curves[k].y)) {
                curve.name += " (same as " + report.modes[k].name + ")";
                break;
            }
        }
        spec.curves.push_back(std::move(curve));
    }
    return spec;
}

void writeMotionPlots(const MotionReport& report, const std::filesystem::path& dir) {
    writePlot(motionPlot(report, MotionQuantity::AngularSpeed), dir / ReportFiles::speedPlot);
    writePlot(motionPlot(report, MotionQuantity::AngularAcceleration),
              dir / ReportFiles::accelerationPlot);
    writePlot(motionPlot(report, MotionQuantity::Deviation), dir / ReportFiles::deviationPlot);
    const bool banks = std::any_of(report.modes.begin(), report.modes.end(),
                                   [](const ModeMotion& m) { return !m.bank.empty(); });
    if (banks)
        writePlot(motionPlot(report, MotionQuantity::Bank), dir / ReportFiles::bankPlot);
}

}  // namespace flypath
