#include "image/plot.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include <OpenImageIO/imagebufalgo.h>

#include "core/error.h"
#include "core/number_format.h"
#include "image/frame_sequence.h"

namespace flypath {

namespace IBA = OIIO::ImageBufAlgo;

namespace {

constexpr Rgb kWhite{1.0f, 1.0f, 1.0f};
constexpr Rgb kBlack{0.0f, 0.0f, 0.0f};
constexpr Rgb kGrid{0.92f, 0.92f, 0.92f};
constexpr Rgb kMarker{0.6f, 0.6f, 0.6f};
constexpr int kTitleSize = 16;
constexpr int kLabelSize = 13;
constexpr int kTickSize = 11;

/// Direct 8-bit pixel access to an RGB ImageBuf, clipped to a region.
class Canvas {
  public:
    Canvas(OIIO::ImageBuf& image, OIIO::ROI clip)
        : pixels_(static_cast<unsigned char*>(image.localpixels())),
          width_(image.spec().width),
          clip_(clip) {}

    void put(int x, int y, const Rgb& c) {
        if (x < clip_.xbegin || x >= clip_.xend || y < clip_.ybegin || y >= clip_.yend)
            return;
        unsigned char* p = pixels_ + (static_cast<std::size_t>(y) * width_ + x) * 3;
        for (int i = 0; i < 3; ++i)
            p[i] = static_cast<unsigned char>(std::lround(c[i] * 255.0f));
    }

    /// A line `thickness` pixels wide (a square brush on a Bresenham line);
    /// with dash > 0, `dash` pixels on and `dash` off.
    void line(int x0, int y0, int x1, int y1, const Rgb& c, int thickness, int dash = 0) {
        int phase = 0;
        line(x0, y0, x1, y1, c, thickness, dash, phase);
    }

    /// The same, the dash pattern continuing from `phase` (pixels drawn so
    /// far along a polyline), which it advances.
    void line(int x0, int y0, int x1, int y1, const Rgb& c, int thickness, int dash, int& phase) {
        const int dx = std::abs(x1 - x0), sx = x0 < x1 ? 1 : -1;
        const int dy = -std::abs(y1 - y0), sy = y0 < y1 ? 1 : -1;
        int error = dx + dy;
        for (int step = phase;; ++step) {
            phase = step;
            if (dash <= 0 || (step / dash) % 2 == 0) {
                for (int by = 0; by < thickness; ++by)
                    for (int bx = 0; bx < thickness; ++bx)
                        put(x0 + bx, y0 + by, c);
            }
            if (x0 == x1 && y0 == y1)
                break;
            const int e2 = 2 * error;
            if (e2 >= dy) {
                error += dy;
                x0 += sx;
            }
            if (e2 <= dx) {
                error += dx;
                y0 += sy;
            }
        }
    }

  private:
    unsigned char* pixels_;
    int width_;
    OIIO::ROI clip_;
};

struct Range {
    double lo = 0.0, hi = 1.0;
};

std::string tickLabel(double value, double step) {
    const int decimals = std::max(0, static_cast<int>(-std::floor(std::log10(step) + 1e-9)));
    if (std::abs(value) < step * 1e-6)
        value = 0.0;  // no "-0"
    return fixedNumber(value, decimals);
}

double tickStep(const std::vector<double>& ticks, const Range& r) {
    return ticks.size() >= 2 ? ticks[1] - ticks[0] : std::max(std::abs(r.hi - r.lo), 1.0);
}

}  // namespace

Rgb curveColour(int index) {
    static const int palette[][3] = {{31, 119, 180},  {255, 127, 14},  {44, 160, 44},
                                     {214, 39, 40},   {148, 103, 189}, {140, 86, 75},
                                     {227, 119, 194}, {188, 189, 34},  {23, 190, 207}};
    const int n = static_cast<int>(sizeof palette / sizeof palette[0]);
    const int* c = palette[((index % n) + n) % n];
    return {static_cast<float>(c[0]) / 255.0f, static_cast<float>(c[1]) / 255.0f,
            static_cast<float>(c[2]) / 255.0f};
}

std::vector<double> niceTicks(double lo, double hi, int target) {
    if (!(hi > lo) || !std::isfinite(lo) || !std::isfinite(hi))
        return {lo};
    const double rough = (hi - lo) / std::max(1, target);
    const double magnitude = std::pow(10.0, std::floor(std::log10(rough)));
    const double normalized = rough / magnitude;
    const double step = (normalized < 1.5   ? 1.0
                         : normalized < 3.0 ? 2.0
                         : normalized < 7.0 ? 5.0
                                            : 10.0) *
                        magnitude;
    std::vector<double> ticks;
    for (double k = std::ceil(lo / step - 1e-9); k * step <= hi + step * 1e-9; k += 1.0) {
        ticks.push_back(k * step);
    }
    return ticks;
}

namespace {

/// Every measure a plot is laid out by, in pixels.
struct PlotMeasures {
    int minWidth = 200, minHeight = 150;        ///< the smallest plot image
    int minAreaWidth = 60, minAreaHeight = 40;  ///< the smallest plot area
    int titleBaseline = 22;                     ///< below the image's top
    int areaTop = 44;                           ///< room for the title and the y label
    int areaBottomMargin = 46;                  ///< room for the x tick labels and the x label
    /// The y label's baseline above the area, the x label's above the image's bottom.
    int axisLabelRise = 8;
    int yTickLabelMargin = 14;  ///< the area's left edge beyond the widest y tick label
    /// The data span ends this far inside the area's right and bottom edges,
    /// so that a line of the default thickness at the range's end stays inside.
    int lineRoom = 2;
    int xTickTarget = 8, yTickTarget = 6;  ///< about how many ticks niceTicks gives
    int tickLength = 4;                    ///< outward from the axes
    int xTickLabelGap = 7;                 ///< the x tick labels' tops below the axis
    int yTickLabelGap = 8;                 ///< the y tick labels' right ends left of the area
    int pointHalfSize = 3;                 ///< a point is a 7x7 square
    int pointLabelGap = 3;                 ///< from the square to its label's left end
    int pointLabelRise = 5;                ///< the label's baseline above the point
    int markerDash = 4;
    // The legend, right of the plot area.
    int legendGap = 12;         ///< between the area's right edge and the legend
    int imageRightMargin = 12;  ///< right of the legend
    int legendPadding = 4;      ///< above the first row and below the last
    int legendRowHeight = 18;
    int swatchInset = 6;  ///< the swatches' left end inside the box
    int swatchLength = 22;
    int legendTextX = 34;        ///< the names' left end inside the box
    int legendTextPadding = 10;  ///< right of the longest name
    int swatchMinThickness = 3;
    int swatchMaxDash = 5;
};

constexpr PlotMeasures kMeasures{};

/// The ranges of the data (every finite point of the curves, segments and
/// points): x padded by kPlotXPadding, y rounded out to whole ticks (or, with
/// equalAspect, padded as x is).
std::array<Range, 2> dataRanges(const PlotSpec& spec) {
    Range xr{std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()};
    Range yr = xr;
    auto include = [&](double x, double y) {
        if (!std::isfinite(x) || !std::isfinite(y))
            return;
        xr.lo = std::min(xr.lo, x);
        xr.hi = std::max(xr.hi, x);
        yr.lo = std::min(yr.lo, y);
        yr.hi = std::max(yr.hi, y);
    };
    for (const PlotCurve& c : spec.curves) {
        for (std::size_t i = 0; i < std::min(c.x.size(), c.y.size()); ++i)
            include(c.x[i], c.y[i]);
    }
    for (const PlotSegments& set : spec.segmentSets) {
        for (const PlotSegment& s : set.segments) {
            include(s.x0, s.y0);
            include(s.x1, s.y1);
        }
    }
    for (const PlotPoint& p : spec.points)
        include(p.x, p.y);
    if (!(xr.lo <= xr.hi))
        xr = {0.0, 1.0};
    if (!(yr.lo <= yr.hi))
        yr = {0.0, 1.0};
    if (spec.yIncludesZero) {
        yr.lo = std::min(yr.lo, 0.0);
        yr.hi = std::max(yr.hi, 0.0);
    }
    if (xr.hi - xr.lo <= 0.0)
        xr = {xr.lo - 0.5, xr.hi + 0.5};
    const double pad = kPlotXPadding * (xr.hi - xr.lo);
    xr = {xr.lo - pad, xr.hi + pad};
    if (yr.hi - yr.lo <= 1e-12 * std::max(1.0, std::abs(yr.hi))) {
        yr.hi = yr.lo + std::max(1.0, std::abs(yr.lo) * 0.1);
    }
    if (spec.equalAspect) {
        const double yPad = kPlotXPadding * (yr.hi - yr.lo);
        yr = {yr.lo - yPad, yr.hi + yPad};
    } else {
        // Round the y range out to whole ticks so the top tick is labelled.
        const std::vector<double> rough = niceTicks(yr.lo, yr.hi);
        const double step = tickStep(rough, yr);
        yr.lo = std::floor(yr.lo / step + 1e-9) * step;
        yr.hi = std::ceil(yr.hi / step - 1e-9) * step;
    }
    return {xr, yr};
}

/// The legend box's width and height: a row per curve, segment set, and the
/// markers and points when there are any.
std::array<int, 2> legendSize(const PlotSpec& spec) {
    int widestName = textExtent(spec.markerName, kTickSize)[0];
    for (const PlotCurve& c : spec.curves)
        widestName = std::max(widestName, textExtent(c.name, kTickSize)[0]);
    for (const PlotSegments& set : spec.segmentSets)
        widestName = std::max(widestName, textExtent(set.name, kTickSize)[0]);
    if (!spec.points.empty())
        widestName = std::max(widestName, textExtent(spec.pointName, kTickSize)[0]);
    const int rows = static_cast<int>(spec.curves.size() + spec.segmentSets.size()) +
                     (spec.markers.empty() ? 0 : 1) + (spec.points.empty() ? 0 : 1);
    return {kMeasures.legendTextX + widestName + kMeasures.legendTextPadding,
            2 * kMeasures.legendPadding + kMeasures.legendRowHeight * rows};
}

/// The width of the widest y tick label of range `r`.
int widestYTick(const Range& r) {
    const std::vector<double> ticks = niceTicks(r.lo, r.hi, kMeasures.yTickTarget);
    const double step = tickStep(ticks, r);
    int widest = 0;
    for (double t : ticks)
        widest = std::max(widest, textExtent(tickLabel(t, step), kTickSize)[0]);
    return widest;
}

/// Where a plot's parts go, and its data's place in pixels.
struct PlotFrame {
    int left = 0, right = 0, top = 0, bottom = 0;  ///< the plot area [left, right) x [top, bottom)
    Range x, y;                                    ///< the data shown
    std::vector<double> xTicks, yTicks;
    double xStep = 1.0, yStep = 1.0;  ///< between ticks, for their labels
    OIIO::ROI area, legend;

    int px(double value) const {
        return left + static_cast<int>(std::lround((value - x.lo) / (x.hi - x.lo) *
                                                   (right - left - kMeasures.lineRoom)));
    }
    int py(double value) const {
        return bottom - kMeasures.lineRoom -
               static_cast<int>(std::lround((value - y.lo) / (y.hi - y.lo) *
                                            (bottom - top - kMeasures.lineRoom)));
    }
};

/// The frame of `spec`'s plot: the y tick labels set the left margin, the
/// legend sits right of the area; with equalAspect the range that is short
/// for its side widens, so that one unit is as long across as up.
PlotFrame frameFor(const PlotSpec& spec) {
    const auto [xRange, yRange] = dataRanges(spec);
    const auto [legendWidth, legendHeight] = legendSize(spec);
    PlotFrame f;
    f.x = xRange;
    f.y = yRange;
    f.top = kMeasures.areaTop;
    f.bottom = spec.height - kMeasures.areaBottomMargin;
    f.right = spec.width - legendWidth - (kMeasures.legendGap + kMeasures.imageRightMargin);
    f.left = widestYTick(f.y) + kMeasures.yTickLabelMargin;
    const int room = kMeasures.lineRoom;
    if (spec.equalAspect && f.right - f.left > room && f.bottom - f.top > room) {
        const double unitsPerPixelX = (f.x.hi - f.x.lo) / (f.right - f.left - room);
        const double unitsPerPixelY = (f.y.hi - f.y.lo) / (f.bottom - f.top - room);
        if (unitsPerPixelX > unitsPerPixelY) {
            const double grow = unitsPerPixelX * (f.bottom - f.top - room) - (f.y.hi - f.y.lo);
            f.y = {f.y.lo - grow / 2, f.y.hi + grow / 2};
        } else {
            const double grow = unitsPerPixelY * (f.right - f.left - room) - (f.x.hi - f.x.lo);
            f.x = {f.x.lo - grow / 2, f.x.hi + grow / 2};
        }
        // The new y ticks may be wider; keep the margin that fits the widest.
        f.left = std::max(f.left, widestYTick(f.y) + kMeasures.yTickLabelMargin);
    }
    f.xTicks = niceTicks(f.x.lo, f.x.hi, kMeasures.xTickTarget);
    f.yTicks = niceTicks(f.y.lo, f.y.hi, kMeasures.yTickTarget);
    f.xStep = tickStep(f.xTicks, f.x);
    f.yStep = tickStep(f.yTicks, f.y);
    if (f.right - f.left < kMeasures.minAreaWidth || f.bottom - f.top < kMeasures.minAreaHeight) {
        throw Error(ExitCode::BadInput, "plot too small for its labels and legend");
    }
    f.area = OIIO::ROI(f.left, f.right, f.top, f.bottom, 0, 1, 0, 3);
    const int legendLeft = f.right + kMeasures.legendGap;
    f.legend =
        OIIO::ROI(legendLeft, legendLeft + legendWidth, f.top, f.top + legendHeight, 0, 1, 0, 3);
    return f;
}

/// A point's mark: a filled square of 2 * pointHalfSize + 1 pixels.
void drawPointMark(Canvas& canvas, int x, int y) {
    const int half = kMeasures.pointHalfSize;
    for (int dy = -half; dy <= half; ++dy)
        canvas.line(x - half, y + dy, x + half, y + dy, kBlack, 1);
}

/// A curve as a polyline; a non-finite point breaks it.
void drawCurve(Canvas& inside, const PlotFrame& f, const PlotCurve& c) {
    bool havePrevious = false;
    int x0 = 0, y0 = 0;
    int phase = 0;
    for (std::size_t i = 0; i < std::min(c.x.size(), c.y.size()); ++i) {
        if (!std::isfinite(c.x[i]) || !std::isfinite(c.y[i])) {
            havePrevious = false;
            continue;
        }
        const int x1 = f.px(c.x[i]), y1 = f.py(c.y[i]);
        if (havePrevious) {
            inside.line(x0, y0, x1, y1, c.colour, c.thickness, c.dash, phase);
        } else {
            inside.line(x1, y1, x1, y1, c.colour, c.thickness, c.dash, phase);
        }
        x0 = x1;
        y0 = y1;
        havePrevious = true;
    }
}

/// Inside the plot area: the grid, the markers, then the curves, segments
/// and points on top.
void drawData(OIIO::ImageBuf& image, const PlotFrame& f, const PlotSpec& spec) {
    Canvas inside(image, f.area);
    for (double t : f.xTicks)
        inside.line(f.px(t), f.top, f.px(t), f.bottom - 1, kGrid, 1);
    for (double t : f.yTicks)
        inside.line(f.left, f.py(t), f.right - 1, f.py(t), kGrid, 1);
    for (double m : spec.markers) {
        if (m >= f.x.lo - 1e-12 && m <= f.x.hi + 1e-12) {
            inside.line(f.px(m), f.top, f.px(m), f.bottom - 1, kMarker, 1, kMeasures.markerDash);
        }
    }
    for (const PlotCurve& c : spec.curves)
        drawCurve(inside, f, c);
    for (const PlotSegments& set : spec.segmentSets) {
        for (const PlotSegment& seg : set.segments) {
            inside.line(f.px(seg.x0), f.py(seg.y0), f.px(seg.x1), f.py(seg.y1), set.colour,
                        set.thickness);
        }
    }
    for (const PlotPoint& p : spec.points) {
        const int x = f.px(p.x), y = f.py(p.y);
        drawPointMark(inside, x, y);
        // Above right of the point, or below it at the top of the plot.
        const int rise = kMeasures.pointLabelRise;
        const int baseline = y - rise - kTickSize < f.top ? y + rise + kTickSize : y - rise;
        drawText(image, x + kMeasures.pointHalfSize + kMeasures.pointLabelGap, baseline, p.label,
                 kTickSize, kBlack, IBA::TextAlignX::Left, IBA::TextAlignY::Baseline, f.area);
    }
}

/// The outline of the rectangle from (x0, y0) to (x1, y1), both corners included.
void drawBox(Canvas& canvas, int x0, int y0, int x1, int y1) {
    canvas.line(x0, y0, x1, y0, kBlack, 1);
    canvas.line(x0, y1, x1, y1, kBlack, 1);
    canvas.line(x0, y0, x0, y1, kBlack, 1);
    canvas.line(x1, y0, x1, y1, kBlack, 1);
}

/// Around the plot area: the axes box, the ticks and their labels, the title
/// and the axis labels.
void drawAxes(OIIO::ImageBuf& image, const PlotFrame& f, const PlotSpec& spec) {
    Canvas everywhere(image, image.roi());
    drawBox(everywhere, f.left - 1, f.top - 1, f.right, f.bottom);
    const int tick = kMeasures.tickLength;
    for (double t : f.xTicks) {
        everywhere.line(f.px(t), f.bottom, f.px(t), f.bottom + tick, kBlack, 1);
        drawText(image, f.px(t), f.bottom + kMeasures.xTickLabelGap, tickLabel(t, f.xStep),
                 kTickSize, kBlack, IBA::TextAlignX::Center, IBA::TextAlignY::Top);
    }
    for (double t : f.yTicks) {
        everywhere.line(f.left - 1 - tick, f.py(t), f.left - 1, f.py(t), kBlack, 1);
        drawText(image, f.left - kMeasures.yTickLabelGap, f.py(t), tickLabel(t, f.yStep), kTickSize,
                 kBlack, IBA::TextAlignX::Right, IBA::TextAlignY::Center);
    }
    drawText(image, spec.width / 2, kMeasures.titleBaseline, spec.title, kTitleSize, kBlack,
             IBA::TextAlignX::Center);
    drawText(image, f.left, f.top - kMeasures.axisLabelRise, spec.yLabel, kLabelSize, kBlack);
    drawText(image, (f.left + f.right) / 2, spec.height - kMeasures.axisLabelRise, spec.xLabel,
             kLabelSize, kBlack, IBA::TextAlignX::Center);
}

/// The legend: a swatch of each curve's and segment set's line, the
/// markers' dashes and the points' mark, each beside its name.
void drawLegend(OIIO::ImageBuf& image, const PlotFrame& f, const PlotSpec& spec) {
    Canvas everywhere(image, image.roi());
    const OIIO::ROI& box = f.legend;
    drawBox(everywhere, box.xbegin, box.ybegin, box.xend - 1, box.yend - 1);
    const int swatchBegin = box.xbegin + kMeasures.swatchInset;
    const int swatchEnd = swatchBegin + kMeasures.swatchLength;
    int rowY = box.ybegin + kMeasures.legendPadding + kMeasures.legendRowHeight / 2;
    const auto name = [&](const std::string& text) {
        drawText(image, box.xbegin + kMeasures.legendTextX, rowY, text, kTickSize, kBlack,
                 IBA::TextAlignX::Left, IBA::TextAlignY::Center);
    };
    for (const PlotCurve& c : spec.curves) {
        everywhere.line(swatchBegin, rowY - 1, swatchEnd, rowY - 1, c.colour,
                        std::max(kMeasures.swatchMinThickness, c.thickness),
                        c.dash > 0 ? std::min(c.dash, kMeasures.swatchMaxDash) : 0);
        name(c.name);
        rowY += kMeasures.legendRowHeight;
    }
    for (const PlotSegments& set : spec.segmentSets) {
        everywhere.line(swatchBegin, rowY - 1, swatchEnd, rowY - 1, set.colour,
                        std::max(kMeasures.swatchMinThickness, set.thickness));
        name(set.name);
        rowY += kMeasures.legendRowHeight;
    }
    if (!spec.markers.empty()) {
        everywhere.line(swatchBegin, rowY, swatchEnd, rowY, kMarker, 1, kMeasures.markerDash);
        name(spec.markerName);
        rowY += kMeasures.legendRowHeight;
    }
    if (!spec.points.empty()) {
        drawPointMark(everywhere, swatchBegin + kMeasures.swatchLength / 2, rowY);
        name(spec.pointName);
    }
}

}  // namespace

OIIO::ImageBuf renderPlot(const PlotSpec& spec, PlotLayout* layout) {
    if (spec.width < kMeasures.minWidth || spec.height < kMeasures.minHeight) {
        throw Error(ExitCode::BadInput, "plots must be at least 200x150 pixels");
    }
    const PlotFrame frame = frameFor(spec);
    if (layout)
        *layout = {frame.area, frame.legend};
    OIIO::ImageBuf image(OIIO::ImageSpec(spec.width, spec.height, 3, OIIO::TypeDesc::UINT8));
    IBA::fill(image, kWhite);
    drawData(image, frame, spec);
    drawAxes(image, frame, spec);
    drawLegend(image, frame, spec);
    return image;
}

void writePlot(const PlotSpec& spec, const std::filesystem::path& file) {
    writeImageAtomically(renderPlot(spec), file);
}

}  // namespace flypath
