#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "image/frame_sequence.h"
#include "path/path_file.h"
#include "render_test_support.h"
#include "report/clearance_plot.h"
#include "report/path_map.h"

using namespace flypath;

namespace {

CameraPath loadTestPath(const std::filesystem::path& file) {
    const PathLoadResult loaded = loadPathFile(file);
    REQUIRE_FALSE(hasErrors(loaded.diagnostics));
    return loaded.path;
}

}  // namespace

TEST_CASE("the path map: positions from above, a view tick per few frames, numbered keys",
          "[report][map]") {
    // corner.yaml: the camera stands still and pans from north (+z) to 60 degrees
    // east, then tilts up.
    const CameraPath path =
        loadTestPath(std::filesystem::path(FLYPATH_TEST_DATA_DIR) / "golden" / "corner.yaml");
    const PlotSpec map = pathMapPlot(path, {OrientationMode::Squad, OrientationMode::Slerp});
    CHECK(map.equalAspect);
    REQUIRE(map.curves.size() == 1);
    CHECK(map.curves[0].x.size() == 49);
    REQUIRE(map.segmentSets.size() == 2);
    CHECK(map.segmentSets[0].name == "squad view");
    CHECK(map.segmentSets[1].name == "slerp view");
    // About kMapTicksPerMode ticks: every frame of 49 (49 / 40 rounds down to 1).
    CHECK(map.segmentSets[0].segments.size() == 49);
    const PlotSegment first = map.segmentSets[1].segments.front();
    CHECK(first.x1 == Approx(first.x0));  // looking north: straight up the map
    CHECK(first.y1 > first.y0);
    const PlotSegment atKey = map.segmentSets[1].segments[24];  // yaw 60: east of north
    CHECK(atKey.x1 - atKey.x0 == Approx(std::sin(radians(60.0)) * (first.y1 - first.y0)));
    // The camera stands still: its three keys share one mark.
    REQUIRE(map.points.size() == 1);
    CHECK(map.points[0].label == "0/1/2");
    CHECK(map.points[0].x == Approx(0.0));
    CHECK(map.points[0].y == Approx(-4.0));
}

TEST_CASE("the path map renders every mode's ticks and the keys, one unit as long both ways",
          "[report][map][image]") {
    const CameraPath path =
        loadTestPath(std::filesystem::path(FLYPATH_SOURCE_DIR) / "paths" / "flythrough.yaml");
    PlotSpec map = pathMapPlot(path, {OrientationMode::Squad, OrientationMode::Euler});
    REQUIRE(map.points.size() == path.keys.size());
    CHECK(map.points[8].label == "8");
    CHECK(map.points[8].y == Approx(path.keys[8].position.z));
    PlotLayout layout;
    const OIIO::ImageBuf image = renderPlot(map, &layout);
    auto count = [&](const Rgb& colour) {
        int n = 0;
        float p[3];
        for (int y = layout.plotArea.ybegin; y < layout.plotArea.yend; ++y) {
            for (int x = layout.plotArea.xbegin; x < layout.plotArea.xend; ++x) {
                image.getpixel(x, y, p);
                n += std::lround(p[0] * 255) == std::lround(colour[0] * 255) &&
                     std::lround(p[1] * 255) == std::lround(colour[1] * 255) &&
                     std::lround(p[2] * 255) == std::lround(colour[2] * 255);
            }
        }
        return n;
    };
    CHECK(count(map.segmentSets[0].colour) > 100);
    CHECK(count(map.segmentSets[1].colour) > 100);
    CHECK(count(map.curves[0].colour) > 100);
    // Equal aspect: a square of data is a square of pixels. Draw one and measure it.
    map.curves.clear();
    map.segmentSets.clear();
    map.points.clear();
    PlotSegments square;
    square.colour = {1.0f, 0.0f, 0.0f};
    square.segments = {{0, 0, 10, 0}, {10, 0, 10, 10}};
    map.segmentSets.push_back(square);
    map.curves.push_back({"range", {-20.0, 20.0}, {-3.0, 3.0}, {1, 1, 1}, 0, 1});
    const OIIO::ImageBuf squareImage = renderPlot(map, &layout);
    int xMin = 1 << 30, xMax = -1, yMin = 1 << 30, yMax = -1;
    float p[3];
    for (int y = layout.plotArea.ybegin; y < layout.plotArea.yend; ++y) {
        for (int x = layout.plotArea.xbegin; x < layout.plotArea.xend; ++x) {
            squareImage.getpixel(x, y, p);
            if (p[0] > 0.9f && p[1] < 0.1f && p[2] < 0.1f) {
                xMin = std::min(xMin, x);
                xMax = std::max(xMax, x);
                yMin = std::min(yMin, y);
                yMax = std::max(yMax, y);
            }
        }
    }
    REQUIRE(xMax > xMin);
    CHECK(std::abs((xMax - xMin) - (yMax - yMin)) <= 2);
}

namespace {

/// A clearance curve along `path`'s frames: `distance(t)` at every frame, inside an
/// object where it is negative.
template <typename Distance>
ClearanceCurve clearanceAlong(const CameraPath& path, double limit, Distance distance) {
    ClearanceCurve curve;
    curve.limit = limit;
    for (const ClearancePoint& point : clearancePoints(path, 0)) {
        const double d = distance(point.time);
        curve.samples.push_back({point, d < 0.0 ? 0.0 : d, d < 0.0, ""});
    }
    return curve;
}

}  // namespace

TEST_CASE("the clearance curve: the distance per point, the limit, the points inside",
          "[report][map][clearance]") {
    const CameraPath path =
        loadTestPath(std::filesystem::path(FLYPATH_TEST_DATA_DIR) / "golden" / "corner.yaml");
    // Below the limit 0.5 between 0.5 s and 1 s, inside an object from 1 s to 1.2 s, and
    // nothing in reach after 1.5 s.
    const ClearanceCurve curve = clearanceAlong(path, 0.5, [](double t) {
        return t < 0.5 ? 2.0 : t < 1.0 ? 0.25 : t < 1.2 ? -1.0 : t < 1.5 ? 3.0 : INFINITY;
    });
    const PlotSpec plot = clearancePlot(curve, {0.0, 1.0, 2.0});
    REQUIRE(plot.curves.size() == 3);
    CHECK(plot.curves[0].y.size() == curve.samples.size());
    CHECK(plot.markers == std::vector<double>{0.0, 1.0, 2.0});
    for (std::size_t i = 0; i < curve.samples.size(); ++i) {
        const ClearanceSample& s = curve.samples[i];
        INFO("t = " << s.point.time);
        if (s.inside) {
            CHECK(plot.curves[0].y[i] == 0.0);
            CHECK(plot.curves[2].y[i] == 0.0);
        } else {
            CHECK(std::isnan(plot.curves[2].y[i]));
            if (std::isfinite(s.distance))
                CHECK(plot.curves[0].y[i] == s.distance);
            else
                CHECK_FALSE(std::isfinite(plot.curves[0].y[i]));
        }
    }
    CHECK(plot.curves[1].y == std::vector<double>{0.5, 0.5});
    CHECK(plot.curves[1].dash > 0);

    SECTION("far surfaces are drawn at ten times the limit, and the axis says so") {
        const ClearanceCurve far = clearanceAlong(path, 0.1, [](double t) { return 1.0 + t; });
        const PlotSpec clipped = clearancePlot(far, {});
        REQUIRE(clipped.curves.size() == 2);  // nothing inside: no third curve
        CHECK(*std::max_element(clipped.curves[0].y.begin(), clipped.curves[0].y.end()) ==
              Approx(kClearancePlotCeiling * 0.1));
        CHECK(clipped.yLabel.find("above 1 drawn at it") != std::string::npos);
    }
    SECTION("the map marks the stretch closer than the limit in red") {
        const PlotSpec map = pathMapPlot(path, {OrientationMode::Squad}, &curve);
        REQUIRE(map.segmentSets.size() == 2);
        const PlotSegments& close = map.segmentSets.back();
        CHECK(close.name == "closer than 0.5");
        std::size_t below = 0;
        for (const ClearanceSample& s : curve.samples)
            below += s.inside || s.distance < 0.5;
        CHECK(close.segments.size() == below);
        PlotLayout layout;
        const OIIO::ImageBuf image = renderPlot(map, &layout);
        int red = 0;
        float p[3];
        for (int y = layout.plotArea.ybegin; y < layout.plotArea.yend; ++y) {
            for (int x = layout.plotArea.xbegin; x < layout.plotArea.xend; ++x) {
                image.getpixel(x, y, p);
                red += std::lround(p[0] * 255) == 214 && std::lround(p[1] * 255) == 39 &&
                       std::lround(p[2] * 255) == 40;
            }
        }
        CHECK(red > 10);
    }
    SECTION("check --plot's image: the map above, the curve below") {
        const auto file = test::freshOutputDir("clearance_map") / "map.png";
        writePathMap(path, {OrientationMode::Squad}, file, &curve);
        const OIIO::ImageBuf image = readRgbImage(file);
        const OIIO::ImageBuf mapOnly = renderPlot(pathMapPlot(path, {OrientationMode::Squad}));
        CHECK(image.spec().width == mapOnly.spec().width);
        CHECK(image.spec().height == mapOnly.spec().height + clearancePlot(curve, {}).height);
    }
}
