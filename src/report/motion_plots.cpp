#include "report/motion_plots.h"

namespace flypath {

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
    }
    spec.markers = report.keyTimes;
    for (std::size_t m = 0; m < report.modes.size(); ++m) {
        const ModeMotion& mode = report.modes[m];
        PlotCurve curve;
        curve.name = mode.name;
        curve.colour = curveColour(static_cast<int>(m));
        curve.x = report.times;
        curve.y = quantity == MotionQuantity::AngularSpeed          ? mode.angularSpeed
                  : quantity == MotionQuantity::AngularAcceleration ? mode.angularAcceleration
                                                                    : mode.deviation;
        spec.curves.push_back(std::move(curve));
    }
    return spec;
}

void writeMotionPlots(const MotionReport& report, const std::filesystem::path& dir) {
    writePlot(motionPlot(report, MotionQuantity::AngularSpeed), dir / ReportFiles::speedPlot);
    writePlot(motionPlot(report, MotionQuantity::AngularAcceleration),
              dir / ReportFiles::accelerationPlot);
    writePlot(motionPlot(report, MotionQuantity::Deviation), dir / ReportFiles::deviationPlot);
}

}  // namespace flypath
