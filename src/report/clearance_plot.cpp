#include "report/clearance_plot.h"

#include <algorithm>
#include <cmath>

#include "core/number_format.h"

namespace flypath {

PlotSpec clearancePlot(const ClearanceCurve& curve, const std::vector<double>& keyTimes) {
    double largest = curve.limit;
    for (const ClearanceSample& s : curve.samples) {
        if (std::isfinite(s.distance) && !s.inside)
            largest = std::max(largest, s.distance);
    }
    const double ceiling = kClearancePlotCeiling * curve.limit;
    const bool clipped = largest > ceiling;

    PlotSpec spec;
    spec.title =
        "Clearance: distance to the nearest surface (limit " + shortNumber(curve.limit) + ")";
    spec.xLabel = "time (s)";
    spec.yLabel = clipped ? "distance (scene units, above " + shortNumber(ceiling) + " drawn at it)"
                          : "distance (scene units)";
    spec.markers = keyTimes;

    PlotCurve distance;
    distance.name = "clearance";
    distance.colour = curveColour(0);
    distance.thickness = 3;
    PlotCurve inside;
    inside.name = "inside an object";
    inside.colour = curveColour(3);
    inside.thickness = 5;
    bool anyInside = false;
    for (const ClearanceSample& s : curve.samples) {
        const double t = s.point.time;
        distance.x.push_back(t);
        distance.y.push_back(s.inside ? 0.0 : std::min(s.distance, clipped ? ceiling : INFINITY));
        inside.x.push_back(t);
        inside.y.push_back(s.inside ? 0.0 : NAN);
        anyInside = anyInside || s.inside;
    }
    PlotCurve limit;
    limit.name = "limit " + shortNumber(curve.limit);
    limit.colour = {0.0f, 0.0f, 0.0f};
    limit.dash = 8;
    limit.thickness = 2;
    if (!curve.samples.empty()) {
        limit.x = {curve.samples.front().point.time, curve.samples.back().point.time};
        limit.y = {curve.limit, curve.limit};
    }
    spec.curves.push_back(std::move(distance));
    spec.curves.push_back(std::move(limit));
    if (anyInside)
        spec.curves.push_back(std::move(inside));
    return spec;
}

}  // namespace flypath
