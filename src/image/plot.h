#pragma once
/// A small line-plot renderer drawing into an OpenImageIO ImageBuf: axes with
/// ticks and tick labels, axis labels, a title, one colour (and dash pattern)
/// per curve, a legend beside the plot, and dashed vertical markers (e.g. key
/// times), which stay clear of the axes: the x range is padded by
/// kPlotXPadding at both ends. Curves are drawn in order without
/// antialiasing, in exactly their colour, so that tests can find every curve
/// by its colour.

#include <filesystem>
#include <string>
#include <vector>

#include <OpenImageIO/imagebuf.h>

#include "image/text.h"

namespace flypath {

struct PlotCurve {
    std::string name;
    std::vector<double> x, y;  ///< same length; non-finite points break the line
    Rgb colour{0.0f, 0.0f, 0.0f};
    /// 0: solid; else `dash` pixels drawn and `dash` left out along the curve,
    /// so that a curve drawn over an equal one leaves it showing.
    int dash = 0;
    int thickness = 2;  ///< pixels
};

/// A straight line from (x0, y0) to (x1, y1), in data units.
struct PlotSegment {
    double x0 = 0, y0 = 0, x1 = 0, y1 = 0;
};

/// Segments drawn in one colour, with one legend entry (e.g. a mode's view
/// directions on a map).
struct PlotSegments {
    std::string name;
    Rgb colour{0.0f, 0.0f, 0.0f};
    std::vector<PlotSegment> segments;
    int thickness = 2;
};

/// A marked and labelled point (e.g. a numbered key on a map), drawn as a
/// black square with its label beside it.
struct PlotPoint {
    double x = 0, y = 0;
    std::string label;
};

struct PlotSpec {
    std::string title;
    std::string xLabel;
    std::string yLabel;
    std::vector<PlotCurve> curves;
    std::vector<double> markers;            ///< x positions of dashed vertical lines
    std::string markerName = "key times";   ///< the markers' legend entry
    std::vector<PlotSegments> segmentSets;  ///< drawn over the curves
    std::vector<PlotPoint> points;          ///< drawn last
    std::string pointName = "keys";         ///< the points' legend entry
    bool yIncludesZero = true;
    /// One data unit is as many pixels across as up (a map); the ranges widen to fit.
    bool equalAspect = false;
    int width = 800;
    int height = 420;
};

/// Where the parts of a rendered plot are, in pixels.
struct PlotLayout {
    OIIO::ROI plotArea;    ///< inside the axes
    OIIO::ROI legendArea;  ///< the legend box, right of the plot area
};

/// The share of the x range added at each end, so that a marker at the
/// first or last x is not hidden by the axes.
constexpr double kPlotXPadding = 0.015;

/// Colour i of the curve palette (Tableau 10 without its grey): distinct,
/// saturated and exact in 8 bits. Wraps after 9.
Rgb curveColour(int index);

/// Tick positions for [lo, hi]: multiples of 1, 2 or 5 times a power of ten,
/// about `target` of them.
std::vector<double> niceTicks(double lo, double hi, int target = 6);

/// Renders the plot as 8-bit RGB.
OIIO::ImageBuf renderPlot(const PlotSpec& spec, PlotLayout* layout = nullptr);
/// Renders and writes the plot atomically (PNG by extension).
void writePlot(const PlotSpec& spec, const std::filesystem::path& file);

}  // namespace flypath
