#include "image/plot.h"

#include <algorithm>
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

OIIO::ImageBuf renderPlot(const PlotSpec& spec, PlotLayout* layout) {
    if (spec.width < 200 || spec.height < 150) {
        throw Error(ExitCode::BadInput, "plots must be at least 200x150 pixels");
    }
    // Data ranges.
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

    // Layout: y tick labels set the left margin; the legend sits right of the plot.
    int widestName = textExtent(spec.markerName, kTickSize)[0];
    for (const PlotCurve& c : spec.curves)
        widestName = std::max(widestName, textExtent(c.name, kTickSize)[0]);
    for (const PlotSegments& set : spec.segmentSets)
        widestName = std::max(widestName, textExtent(set.name, kTickSize)[0]);
    if (!spec.points.empty())
        widestName = std::max(widestName, textExtent(spec.pointName, kTickSize)[0]);
    const int legendRows = static_cast<int>(spec.curves.size() + spec.segmentSets.size()) +
                           (spec.markers.empty() ? 0 : 1) + (spec.points.empty() ? 0 : 1);
    const int legendWidth = 24 + 8 + widestName + 12;
    const int legendHeight = 8 + 18 * legendRows;
    const int top = 44;
    const int bottom = spec.height - 46;
    const int right = spec.width - legendWidth - 24;
    auto widestTickOf = [](const std::vector<double>& ticks, double step) {
        int widest = 0;
        for (double t : ticks)
            widest = std::max(widest, textExtent(tickLabel(t, step), kTickSize)[0]);
        return widest;
    };
    int left =
        widestTickOf(niceTicks(yr.lo, yr.hi, 6), tickStep(niceTicks(yr.lo, yr.hi, 6), yr)) + 14;
    if (spec.equalAspect && right - left > 2 && bottom - top > 2) {
        // One unit is as long across as up: widen the range that is short for its side.
        const double unitsPerPixelX = (xr.hi - xr.lo) / (right - left - 2);
        const double unitsPerPixelY = (yr.hi - yr.lo) / (bottom - top - 2);
        if (unitsPerPixelX > unitsPerPixelY) {
            const double grow = unitsPerPixelX * (bottom - top - 2) - (yr.hi - yr.lo);
            yr = {yr.lo - grow / 2, yr.hi + grow / 2};
        } else {
            const double grow = unitsPerPixelY * (right - left - 2) - (xr.hi - xr.lo);
            xr = {xr.lo - grow / 2, xr.hi + grow / 2};
        }
        // The new y ticks may be wider; keep the margin that fits the widest.
        left = std::max(left, widestTickOf(niceTicks(yr.lo, yr.hi, 6),
                                           tickStep(niceTicks(yr.lo, yr.hi, 6), yr)) +
                                  14);
    }
    const std::vector<double> xTicks = niceTicks(xr.lo, xr.hi, 8);
    const std::vector<double> yTicks = niceTicks(yr.lo, yr.hi, 6);
    const double xStep = tickStep(xTicks, xr);
    const double yStep = tickStep(yTicks, yr);
    if (right - left < 60 || bottom - top < 40) {
        throw Error(ExitCode::BadInput, "plot too small for its labels and legend");
    }
    const OIIO::ROI area(left, right, top, bottom, 0, 1, 0, 3);
    const OIIO::ROI legend(right + 12, right + 12 + legendWidth, top, top + legendHeight, 0, 1, 0,
                           3);
    if (layout)
        *layout = {area, legend};

    OIIO::ImageBuf image(OIIO::ImageSpec(spec.width, spec.height, 3, OIIO::TypeDesc::UINT8));
    IBA::fill(image, kWhite);
    Canvas inside(image, area);
    Canvas everywhere(image, image.roi());

    auto px = [&](double x) {
        return left +
               static_cast<int>(std::lround((x - xr.lo) / (xr.hi - xr.lo) * (right - left - 2)));
    };
    auto py = [&](double y) {
        return bottom - 2 -
               static_cast<int>(std::lround((y - yr.lo) / (yr.hi - yr.lo) * (bottom - top - 2)));
    };

    // Grid, markers, then the curves on top.
    for (double t : xTicks)
        inside.line(px(t), top, px(t), bottom - 1, kGrid, 1);
    for (double t : yTicks)
        inside.line(left, py(t), right - 1, py(t), kGrid, 1);
    for (double m : spec.markers) {
        if (m >= xr.lo - 1e-12 && m <= xr.hi + 1e-12) {
            inside.line(px(m), top, px(m), bottom - 1, kMarker, 1, 4);
        }
    }
    for (const PlotCurve& c : spec.curves) {
        bool havePrevious = false;
        int x0 = 0, y0 = 0;
        int phase = 0;
        for (std::size_t i = 0; i < std::min(c.x.size(), c.y.size()); ++i) {
            if (!std::isfinite(c.x[i]) || !std::isfinite(c.y[i])) {
                havePrevious = false;
                continue;
            }
            const int x1 = px(c.x[i]), y1 = py(c.y[i]);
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

    for (const PlotSegments& set : spec.segmentSets) {
        for (const PlotSegment& seg : set.segments) {
            inside.line(px(seg.x0), py(seg.y0), px(seg.x1), py(seg.y1), set.colour, set.thickness);
        }
    }
    for (const PlotPoint& p : spec.points) {
        const int x = px(p.x), y = py(p.y);
        for (int dy = -3; dy <= 3; ++dy)
            inside.line(x - 3, y + dy, x + 3, y + dy, kBlack, 1);
        // Above right of the point, or below it at the top of the plot.
        const int baseline = y - 5 - kTickSize < top ? y + 5 + kTickSize : y - 5;
        drawText(image, x + 6, baseline, p.label, kTickSize, kBlack, IBA::TextAlignX::Left,
                 IBA::TextAlignY::Baseline, area);
    }

    // Axes box, ticks and their labels.
    everywhere.line(left - 1, top - 1, right, top - 1, kBlack, 1);
    everywhere.line(left - 1, bottom, right, bottom, kBlack, 1);
    everywhere.line(left - 1, top - 1, left - 1, bottom, kBlack, 1);
    everywhere.line(right, top - 1, right, bottom, kBlack, 1);
    for (double t : xTicks) {
        everywhere.line(px(t), bottom, px(t), bottom + 4, kBlack, 1);
        drawText(image, px(t), bottom + 7, tickLabel(t, xStep), kTickSize, kBlack,
                 IBA::TextAlignX::Center, IBA::TextAlignY::Top);
    }
    for (double t : yTicks) {
        everywhere.line(left - 5, py(t), left - 1, py(t), kBlack, 1);
        drawText(image, left - 8, py(t), tickLabel(t, yStep), kTickSize, kBlack,
                 IBA::TextAlignX::Right, IBA::TextAlignY::Center);
    }
    drawText(image, spec.width / 2, 22, spec.title, kTitleSize, kBlack, IBA::TextAlignX::Center);
    drawText(image, left, top - 8, spec.yLabel, kLabelSize, kBlack);
    drawText(image, (left + right) / 2, spec.height - 8, spec.xLabel, kLabelSize, kBlack,
             IBA::TextAlignX::Center);

    // Legend: a swatch of each curve's line, and the markers' dashes.
    everywhere.line(legend.xbegin, legend.ybegin, legend.xend - 1, legend.ybegin, kBlack, 1);
    everywhere.line(legend.xbegin, legend.yend - 1, legend.xend - 1, legend.yend - 1, kBlack, 1);
    everywhere.line(legend.xbegin, legend.ybegin, legend.xbegin, legend.yend - 1, kBlack, 1);
    everywhere.line(legend.xend - 1, legend.ybegin, legend.xend - 1, legend.yend - 1, kBlack, 1);
    int rowY = legend.ybegin + 4 + 9;
    for (const PlotCurve& c : spec.curves) {
        everywhere.line(legend.xbegin + 6, rowY - 1, legend.xbegin + 6 + 22, rowY - 1, c.colour,
                        std::max(3, c.thickness), c.dash > 0 ? std::min(c.dash, 5) : 0);
        drawText(image, legend.xbegin + 6 + 24 + 4, rowY, c.name, kTickSize, kBlack,
                 IBA::TextAlignX::Left, IBA::TextAlignY::Center);
        rowY += 18;
    }
    for (const PlotSegments& set : spec.segmentSets) {
        everywhere.line(legend.xbegin + 6, rowY - 1, legend.xbegin + 6 + 22, rowY - 1, set.colour,
                        std::max(3, set.thickness));
        drawText(image, legend.xbegin + 6 + 24 + 4, rowY, set.name, kTickSize, kBlack,
                 IBA::TextAlignX::Left, IBA::TextAlignY::Center);
        rowY += 18;
    }
    if (!spec.markers.empty()) {
        everywhere.line(legend.xbegin + 6, rowY, legend.xbegin + 6 + 22, rowY, kMarker, 1, 4);
        drawText(image, legend.xbegin + 6 + 24 + 4, rowY, spec.markerName, kTickSize, kBlack,
                 IBA::TextAlignX::Left, IBA::TextAlignY::Center);
        rowY += 18;
    }
    if (!spec.points.empty()) {
        for (int dy = -3; dy <= 3; ++dy)
            everywhere.line(legend.xbegin + 14, rowY + dy, legend.xbegin + 20, rowY + dy, kBlack,
                            1);
        drawText(image, legend.xbegin + 6 + 24 + 4, rowY, spec.pointName, kTickSize, kBlack,
                 IBA::TextAlignX::Left, IBA::TextAlignY::Center);
    }
    return image;
}

void writePlot(const PlotSpec& spec, const std::filesystem::path& file) {
    writeImageAtomically(renderPlot(spec), file);
}

}  // namespace flypath
