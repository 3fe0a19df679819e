#include <catch2/catch.hpp>

#include <cmath>

#include "image/plot.h"
#include "image_test_support.h"
#include "path/path_file.h"
#include "report/motion_plots.h"
#include "report/path_motion.h"

using namespace flypath;

namespace {

/// Pixels of exactly `colour` (8-bit) inside `roi`.
int pixelsOfColour(const OIIO::ImageBuf& image, const Rgb& colour, OIIO::ROI roi) {
    int count = 0;
    float p[3];
    for (int y = roi.ybegin; y < roi.yend; ++y) {
        for (int x = roi.xbegin; x < roi.xend; ++x) {
            image.getpixel(x, y, p);
            bool same = true;
            for (int c = 0; c < 3; ++c) {
                same = same && std::lround(p[c] * 255.0f) == std::lround(colour[c] * 255.0f);
            }
            if (same)
                ++count;
        }
    }
    return count;
}

PlotSpec threeCurves() {
    PlotSpec spec;
    spec.title = "angular speed";
    spec.xLabel = "time (s)";
    spec.yLabel = "deg/s";
    for (int k = 0; k < 3; ++k) {
        PlotCurve c;
        c.name = k == 0 ? "squad" : k == 1 ? "euler" : "slerp";
        c.colour = curveColour(k);
        for (int i = 0; i <= 100; ++i) {
            c.x.push_back(i * 0.05);
            c.y.push_back(10.0 * k + 20.0 * std::sin(i * 0.1 + k));
        }
        spec.curves.push_back(c);
    }
    spec.markers = {0.0, 2.0, 5.0};
    return spec;
}

}  // namespace

TEST_CASE("niceTicks picks round steps", "[image]") {
    CHECK(niceTicks(0.0, 10.0, 5) == std::vector<double>{0, 2, 4, 6, 8, 10});
    const auto t = niceTicks(-0.3, 0.7, 5);
    REQUIRE(t.size() >= 4);
    CHECK(t.front() == Approx(-0.2));
    CHECK(t[1] - t[0] == Approx(0.2));
    CHECK(niceTicks(3.0, 3.0).size() == 1);
}

TEST_CASE("the curve palette has distinct colours", "[image]") {
    for (int i = 0; i < 9; ++i) {
        for (int j = i + 1; j < 9; ++j)
            CHECK(curveColour(i) != curveColour(j));
    }
}

TEST_CASE("a plot shows every curve in its colour inside the axes", "[image]") {
    const PlotSpec spec = threeCurves();
    PlotLayout layout;
    const OIIO::ImageBuf image = renderPlot(spec, &layout);
    CHECK(image.spec().width == spec.width);
    CHECK(image.spec().height == spec.height);
    CHECK(layout.plotArea.xend <= layout.legendArea.xbegin);  // the legend covers no curve
    for (const PlotCurve& c : spec.curves) {
        INFO(c.name);
        CHECK(pixelsOfColour(image, c.colour, layout.plotArea) > 200);
        CHECK(pixelsOfColour(image, c.colour, layout.legendArea) > 20);  // its legend swatch
    }
    CHECK(pixelsOfColour(image, curveColour(5), image.roi()) == 0);  // no stray colours
}

TEST_CASE("a plot without a curve has none of its colour", "[image]") {
    PlotSpec spec = threeCurves();
    spec.curves.pop_back();
    PlotLayout layout;
    const OIIO::ImageBuf image = renderPlot(spec, &layout);
    CHECK(pixelsOfColour(image, curveColour(2), image.roi()) == 0);
    CHECK(pixelsOfColour(image, curveColour(0), layout.plotArea) > 200);
}

TEST_CASE("a plot draws text (title, ticks, legend names) and writes a PNG", "[image]") {
    const PlotSpec spec = threeCurves();
    PlotLayout layout;
    const OIIO::ImageBuf image = renderPlot(spec, &layout);
    // Dark text pixels above the plot area (title, y label) and left of it (ticks).
    const Rgb black{0.0f, 0.0f, 0.0f};
    CHECK(pixelsOfColour(image, black, OIIO::ROI(0, spec.width, 0, layout.plotArea.ybegin - 2)) >
          20);
    CHECK(pixelsOfColour(image, black, OIIO::ROI(0, layout.plotArea.xbegin - 6, 0, spec.height)) >
          20);
    const auto dir = test::freshOutputDir("plot");
    writePlot(spec, dir / "speed.png");
    CHECK(std::filesystem::exists(dir / "speed.png"));
}

TEST_CASE("coinciding motion curves stay distinguishable and the legend says they coincide",
          "[image][report][plot]") {
    // compare_tiny.yaml has two keys: squad and slerp are the same curve.
    const CameraPath path =
        loadPathFileOrThrow(std::filesystem::path(FLYPATH_TEST_DATA_DIR) / "compare_tiny.yaml");
    const MotionReport report = measurePathMotion(
        path, {OrientationMode::Squad, OrientationMode::Euler, OrientationMode::Slerp});
    const PlotSpec spec = motionPlot(report, MotionQuantity::AngularSpeed);
    REQUIRE(spec.curves.size() == 3);
    CHECK(spec.curves[0].name == "squad");
    CHECK(spec.curves[1].name == "euler");
    CHECK(spec.curves[2].name == "slerp (same as squad)");
    CHECK(spec.curves[0].dash == 0);
    CHECK(spec.curves[2].dash > 0);
    PlotLayout layout;
    const OIIO::ImageBuf image = renderPlot(spec, &layout);
    // squad shows through the gaps of slerp's dashes, and slerp is drawn.
    CHECK(pixelsOfColour(image, spec.curves[0].colour, layout.plotArea) > 200);
    CHECK(pixelsOfColour(image, spec.curves[2].colour, layout.plotArea) > 100);
}

TEST_CASE("key-time markers at the first and last time are visible inside the axes",
          "[image][plot]") {
    PlotSpec spec = threeCurves();
    spec.markers = {0.0, 5.0};  // the x range's ends
    PlotLayout layout;
    const OIIO::ImageBuf image = renderPlot(spec, &layout);
    const Rgb marker{0.6f, 0.6f, 0.6f};
    const OIIO::ROI area = layout.plotArea;
    const int edge = area.width() / 20;
    // Apart from the axes (3 pixels or more), not merged into them.
    const OIIO::ROI left(area.xbegin + 3, area.xbegin + edge, area.ybegin, area.yend, 0, 1, 0, 3);
    const OIIO::ROI right(area.xend - edge, area.xend - 3, area.ybegin, area.yend, 0, 1, 0, 3);
    // A dashed line the height of the plot: half its pixels drawn.
    CHECK(pixelsOfColour(image, marker, left) > area.height() / 4);
    CHECK(pixelsOfColour(image, marker, right) > area.height() / 4);
}
