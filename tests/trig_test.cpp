#include <cmath>
#include <limits>
#include <random>

#include <catch2/catch.hpp>

#include "rotation/quaternion.h"
#include "rotation/trig.h"

using namespace flypath;

TEST_CASE("arcCos agrees with std::acos", "[rotation]") {
    auto worst = [](int count, auto next) {
        double error = 0.0;
        for (int i = 0; i < count; ++i) {
            const double c = next(i);
            error = std::max(error, std::abs(arcCos(c) - std::acos(c)));
        }
        return error;
    };
    SECTION("densely over [-1, 1], the branch points +-1/2 included") {
        const int n = 400000;
        CHECK(worst(n + 1, [&](int i) { return -1.0 + 2.0 * i / n; }) < 1e-15);
        for (double c : {-0.5, 0.5, -1.0 + 0x1p-53, 1.0 - 0x1p-53}) {
            for (double neighbour : {std::nextafter(c, -1.0), c, std::nextafter(c, 1.0)})
                CHECK(std::abs(arcCos(neighbour) - std::acos(neighbour)) < 1e-15);
        }
        CHECK(arcCos(1.0) == 0.0);
        CHECK(arcCos(-1.0) == Approx(kPi).epsilon(1e-16));
    }
    SECTION("near +-1, where the arcs are short or nearly a half turn") {
        // 1 - 2^-k: the angle is about 2^((1 - k) / 2).
        CHECK(worst(52, [](int k) { return 1.0 - std::ldexp(1.0, -k - 1); }) < 1e-15);
        CHECK(worst(52, [](int k) { return -1.0 + std::ldexp(1.0, -k - 1); }) < 1e-15);
        // The small angles keep their relative accuracy.
        for (double angle : {1e-3, 1e-5, 1e-7}) {
            const double c = std::cos(angle);
            CHECK(arcCos(c) == Approx(std::acos(c)).epsilon(1e-15));
        }
    }
    SECTION("random dot products of unit quaternions") {
        std::mt19937_64 random(1213);
        std::uniform_real_distribution<double> dot(-1.0, 1.0);
        CHECK(worst(200000, [&](int) { return dot(random); }) < 1e-15);
    }
    SECTION("outside [-1, 1] it is libm's NaN") {
        CHECK(std::isnan(arcCos(1.0000001)));
        CHECK(std::isnan(arcCos(-2.0)));
        CHECK(std::isnan(arcCos(std::numeric_limits<double>::quiet_NaN())));
    }
}
