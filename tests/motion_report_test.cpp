#include <catch2/catch.hpp>

#include <fstream>
#include <sstream>

#include "image_test_support.h"
#include "report/motion_plots.h"
#include "report/motion_report.h"
#include "rotation/euler.h"
#include "rotation/orientation_track.h"

using namespace flypath;

namespace {

MotionSource trackSource(const std::string& name, const OrientationTrack& track) {
    return {name, [&track](double t) { return track.at(t); },
            [&track](double t) { return track.angularVelocity(t); },
            [&track](double t) { return track.angularAcceleration(t); }};
}

/// Frames 0 .. n-1 at `fps`.
void frameTimes(int n, double fps, std::vector<int>& frames, std::vector<double>& times) {
    frames.clear();
    times.clear();
    for (int i = 0; i < n; ++i) {
        frames.push_back(i);
        times.push_back(i / fps);
    }
}

/// The gimbal path's keys: pitch 60 to pitch 120 over the top, written
/// canonically as YXZ (0, 60, 0) and (180, 60, 180), two seconds apart.
struct GimbalTracks {
    EulerSequence yxz = *parseEulerSequence("YXZ");
    std::unique_ptr<OrientationTrack> squad, euler;
    GimbalTracks() {
        const EulerAngles a{0.0, 60.0, 0.0}, b{180.0, 60.0, 180.0};
        OrientationKeys keys{{0.0, 2.0}, {quatFromEuler(yxz, a), quatFromEuler(yxz, b)}};
        squad = makeOrientationTrack(OrientationMode::Squad, keys);
        euler = makeEulerTrack(EulerKeys{yxz, {0.0, 2.0}, {a, b}});
    }

    /// The report of squad then euler over the two seconds at `fps`.
    MotionReport report(double fps, bool withEuler = true) const {
        std::vector<int> frames;
        std::vector<double> times;
        frameTimes(static_cast<int>(2.0 * fps) + 1, fps, frames, times);
        std::vector<MotionSource> sources{trackSource("squad", *squad)};
        if (withEuler)
            sources.push_back(trackSource("euler", *euler));
        return measureMotion(sources, frames, times, {0.0, 2.0});
    }
};

}  // namespace

TEST_CASE("a steady turn has constant speed, no acceleration, and its angle in total", "[report]") {
    const Quat a = identityQuat();
    const Quat b = quatFromAxisAngle(Vec3(0, 1, 0), radians(90.0));
    const auto slerp = makeOrientationTrack(OrientationMode::Slerp, {{0.0, 1.0}, {a, b}});
    std::vector<int> frames;
    std::vector<double> times;
    frameTimes(25, 24.0, frames, times);
    const MotionReport report =
        measureMotion({trackSource("slerp", *slerp)}, frames, times, {0.0, 1.0});
    REQUIRE(report.modes.size() == 1);
    const ModeMotion& m = report.modes[0];
    for (std::size_t i = 0; i < frames.size(); ++i) {
        CHECK(m.angularSpeed[i] == Approx(90.0).epsilon(1e-6));
        CHECK(m.angularAcceleration[i] == Approx(0.0).margin(1e-2));
        CHECK(m.deviation[i] == 0.0);
    }
    CHECK(m.totalRotation == Approx(90.0).epsilon(1e-9));
    const auto summary = summarize(report);
    CHECK(summary[0].peakSpeed == Approx(90.0).epsilon(1e-6));
    CHECK(summary[0].maxDeviation == 0.0);
}

TEST_CASE("deviation is the angle to the first mode, and its peak has a frame", "[report]") {
    const Quat a = identityQuat();
    const Quat b = quatFromAxisAngle(Vec3(0, 1, 0), radians(90.0));
    const auto moving = makeOrientationTrack(OrientationMode::Slerp, {{0.0, 1.0}, {a, b}});
    const auto still = makeOrientationTrack(OrientationMode::Slerp, {{0.0, 1.0}, {a, a}});
    std::vector<int> frames;
    std::vector<double> times;
    frameTimes(11, 10.0, frames, times);
    const MotionReport report = measureMotion(
        {trackSource("still", *still), trackSource("moving", *moving)}, frames, times, {});
    for (std::size_t i = 0; i < frames.size(); ++i) {
        CHECK(report.modes[1].deviation[i] == Approx(9.0 * static_cast<double>(i)).margin(1e-9));
    }
    const auto summary = summarize(report);
    CHECK(summary[1].maxDeviation == Approx(90.0));
    CHECK(summary[1].maxDeviationFrame == 10);
    CHECK(summary[0].totalRotation == 0.0);
    CHECK(summary[1].totalRotation == Approx(90.0));
}

TEST_CASE("on the gimbal keys euler's peak angular speed is above squad's", "[report]") {
    const MotionReport report = GimbalTracks().report(24.0);
    const auto summary = summarize(report);
    // squad turns 60 degrees about x at constant speed: 30 deg/s, 60 in total;
    // euler spins yaw and roll through 180 degrees each (about 46.6 deg/s).
    CHECK(summary[0].peakSpeed == Approx(30.0).epsilon(1e-4));
    CHECK(summary[0].totalRotation == Approx(60.0).epsilon(1e-6));
    CHECK(summary[1].peakSpeed > 1.5 * summary[0].peakSpeed);          // about 46.6 deg/s
    CHECK(summary[1].totalRotation > 1.5 * summary[0].totalRotation);  // about 93 degrees
    CHECK(summary[1].maxDeviation > 10.0);
    // Both end at the same orientation.
    CHECK(report.modes[1].deviation.back() == Approx(0.0).margin(1e-6));
}

TEST_CASE("the report files: CSV layout, summary table, one plot per quantity", "[report]") {
    const MotionReport report = GimbalTracks().report(6.0);
    const auto dir = test::freshOutputDir("motion_report");
    const auto summary = writeMotionReport(report, dir);
    REQUIRE(summary.size() == 2);

    std::ifstream csv(dir / ReportFiles::motionCsv);
    std::string header, first;
    std::getline(csv, header);
    std::getline(csv, first);
    CHECK(header ==
          "frame,time,mode,angular_speed_deg_s,angular_acceleration_deg_s2,deviation_deg");
    CHECK(first.rfind("0,0,squad,", 0) == 0);
    int rows = 1;
    for (std::string line; std::getline(csv, line);)
        ++rows;
    CHECK(rows == 13 * 2);

    std::ifstream summaryCsv(dir / ReportFiles::summaryCsv);
    std::getline(summaryCsv, header);
    CHECK(header.rfind("mode,peak_angular_speed_deg_s,", 0) == 0);

    const std::string table = formatSummaryTable(summary);
    CHECK_THAT(table, Catch::Contains("peak speed"));
    CHECK_THAT(table, Catch::Contains("max deviation from squad"));
    CHECK_THAT(table, Catch::Contains("euler"));
    std::ifstream text(dir / ReportFiles::summaryText);
    std::stringstream saved;
    saved << text.rdbuf();
    CHECK(saved.str() == table);

    for (const char* plot :
         {ReportFiles::speedPlot, ReportFiles::accelerationPlot, ReportFiles::deviationPlot}) {
        INFO(plot);
        OIIO::ImageBuf image((dir / plot).string());
        REQUIRE(image.read(0, 0, true, OIIO::TypeDesc::UINT8));
        // Each mode's colour is on the image.
        for (int m = 0; m < 2; ++m) {
            const Rgb c = curveColour(m);
            int count = 0;
            float p[3];
            for (int y = 0; y < image.spec().height; ++y) {
                for (int x = 0; x < image.spec().width; ++x) {
                    image.getpixel(x, y, p);
                    if (std::lround(p[0] * 255) == std::lround(c[0] * 255) &&
                        std::lround(p[1] * 255) == std::lround(c[1] * 255) &&
                        std::lround(p[2] * 255) == std::lround(c[2] * 255)) {
                        ++count;
                    }
                }
            }
            CHECK(count > 100);
        }
    }
}

TEST_CASE("motion plots label their axes and mark the key times", "[report]") {
    const MotionReport report = GimbalTracks().report(2.0, false);
    const PlotSpec speed = motionPlot(report, MotionQuantity::AngularSpeed);
    CHECK(speed.yLabel == "angular speed (deg/s)");
    CHECK(speed.xLabel == "time (s)");
    CHECK(speed.markers == std::vector<double>{0.0, 2.0});
    REQUIRE(speed.curves.size() == 1);
    CHECK(speed.curves[0].name == "squad");
    CHECK(motionPlot(report, MotionQuantity::AngularAcceleration).yLabel ==
          "angular acceleration (deg/s^2)");
    CHECK(motionPlot(report, MotionQuantity::Deviation).title == "Deviation from squad");
}
