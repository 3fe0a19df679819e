// The last line of defence: no nan or infinity reaches a scene or `sample`'s
// output (core/exact_number.h). The path limits keep sampled numbers finite,
// so these poses are built by hand: no valid path file produces them.

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <limits>
#include <random>
#include <sstream>
#include <vector>

#include "commands/sample_command.h"
#include "core/exact_number.h"
#include "core/exit_status.h"
#include "pov/scene_writer.h"

using namespace flypath;

namespace {

/// Poses with one non-finite number each, in every field that is written.
std::vector<Pose> nonFinitePoses() {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const double inf = std::numeric_limits<double>::infinity();
    std::vector<Pose> poses(6);
    poses[0].time = nan;
    poses[1].position.y = inf;
    poses[2].position.z = -inf;
    poses[3].orientation = Quat(nan, 0.0, 0.0, 0.0);
    poses[4].orientation = Quat(1.0, 0.0, inf, 0.0);
    poses[5].fov = nan;
    return poses;
}

}  // namespace

TEST_CASE("exactNumber writes what printf's %.17g writes", "[core]") {
    std::vector<double> values = {0.0,
                                  -0.0,
                                  1.0,
                                  0.1,
                                  -2.5,
                                  1e-300,
                                  5e-324,
                                  1e16,
                                  1e17,
                                  1e21,
                                  -1e-5,
                                  1e-4,
                                  123456789012345678.0,
                                  1.0 / 24,
                                  1.0 / 3,
                                  std::numeric_limits<double>::max()};
    std::mt19937_64 random(20261216);
    for (int i = 0; i < 20000; ++i) {
        const std::uint64_t bits = random();
        double any = 0.0;
        std::memcpy(&any, &bits, sizeof any);
        if (std::isfinite(any))
            values.push_back(any);
        values.push_back(
            std::ldexp(static_cast<double>(random() >> 11), static_cast<int>(random() % 100) - 70));
        values.push_back(
            static_cast<double>(static_cast<std::int64_t>(random() % 2000001) - 1000000) / 1000.0);
    }
    for (double v : values) {
        char expected[40];
        std::snprintf(expected, sizeof expected, "%.17g", v);
        INFO("value " << expected);
        REQUIRE(exactNumber(v, "x") == expected);
    }
}

TEST_CASE("appendFixedNumber writes what printf's %.*f writes", "[core]") {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const double inf = std::numeric_limits<double>::infinity();
    // Ties exactly representable (0.25 to 1 decimal, 0.0625 to 3), the signs of
    // zero and of small negatives, the largest doubles, nan and infinity.
    std::vector<double> values = {0.0,    -0.0,     0.25,
                                  -0.25,  0.35,     2.5,
                                  0.05,   0.0625,   -0.0625,
                                  1e-30,  -1e-7,    1e22,
                                  1e300,  -1e300,   5e-324,
                                  nan,    -nan,     inf,
                                  -inf,   1.0 / 3,  123456.789,
                                  0.0005, 0.9995,   9.95,
                                  99.95,  1.0 / 24, std::numeric_limits<double>::max()};
    std::mt19937_64 random(20261216);
    for (int i = 0; i < 20000; ++i) {
        const std::uint64_t bits = random();
        double any = 0.0;
        std::memcpy(&any, &bits, sizeof any);
        values.push_back(any);
        values.push_back(
            std::ldexp(static_cast<double>(random() >> 11), static_cast<int>(random() % 80) - 60));
        // Numbers check's tables hold: times, lengths, degrees, on and near the last digit.
        values.push_back(
            static_cast<double>(static_cast<std::int64_t>(random() % 20000001) - 10000000) /
            2000.0);
    }
    for (double v : values) {
        for (int decimals : {0, 1, 3, 17}) {
            char expected[400];
            std::snprintf(expected, sizeof expected, "%.*f", decimals, v);
            std::string text = "row ";
            appendFixedNumber(text, v, decimals);
            INFO("value " << expected << ", " << decimals << " decimals");
            REQUIRE(text == std::string("row ") + expected);
        }
    }
}

TEST_CASE("exactNumber reads back exactly and refuses nan and infinity", "[core]") {
    CHECK(exactNumber(0.1, "x") == "0.10000000000000001");
    CHECK(exactNumber(-2.5, "x") == "-2.5");
    CHECK(std::stod(exactNumber(1.0 / 3.0, "x")) == 1.0 / 3.0);
    CHECK_THROWS_AS(exactNumber(std::numeric_limits<double>::quiet_NaN(), "x"), NonFiniteOutput);
    CHECK_THROWS_WITH(exactNumber(-std::numeric_limits<double>::infinity(), "a POV-Ray scene"),
                      Catch::Contains("(-inf) was about to be written into a POV-Ray scene"));

    // A bug, not bad input: main's handler exits 70 and says so.
    std::ostringstream err;
    const int code = runReportingErrors(
        [] { return exactNumber(std::numeric_limits<double>::quiet_NaN(), "x").empty() ? 0 : 0; },
        err);
    CHECK(code == static_cast<int>(ExitCode::InternalError));
    CHECK(err.str().find("flypath: internal error: a non-finite number") == 0);
}

TEST_CASE("a scene is never written with a non-finite number", "[pov]") {
    // emit once wrote `angle -nan` and `matrix <-nan, ...>`.
    for (const Pose& pose : nonFinitePoses())
        CHECK_THROWS_AS(frameSceneText(pose, "scene.pov", 320, 240), NonFiniteOutput);
    CHECK_NOTHROW(frameSceneText(Pose(), "scene.pov", 320, 240));
}

TEST_CASE("sample's CSV and JSON never hold a non-finite number", "[sampling]") {
    CameraPath path;
    for (const Pose& pose : nonFinitePoses()) {
        std::ostringstream csv;
        CHECK_THROWS_AS(writeSamplesCsv(csv, {Pose(), pose}), NonFiniteOutput);
        std::ostringstream json;
        CHECK_THROWS_AS(writeSamplesJson(json, path, {pose}), NonFiniteOutput);
    }
    std::ostringstream csv;
    writeSamplesCsv(csv, {Pose()});
    CHECK(csv.str().find("nan") == std::string::npos);
}
