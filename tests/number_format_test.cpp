// core/number_format.h beside printf: every form writes what printf's format
// writes (exactNumber's own comparison is in exact_number_test.cpp).

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "core/number_format.h"

using namespace flypath;

namespace {

std::string printed(const char* format, int precision, double value) {
    char buffer[512];
    std::snprintf(buffer, sizeof buffer, format, precision, value);
    return buffer;
}

/// Hand-picked values, the non-finite ones and random bit patterns (fixed seed).
std::vector<double> testValues() {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const double inf = std::numeric_limits<double>::infinity();
    std::vector<double> values = {0.0,      -0.0,    1.0,
                                  0.1,      -2.5,    1e-300,
                                  5e-324,   1e16,    1e17,
                                  1e21,     -1e-5,   1e-4,
                                  0.05,     -0.05,   0.049,
                                  -0.04,    1e6,     1234567.0,
                                  1.0 / 3,  2.0 / 3, nan,
                                  -nan,     inf,     -inf,
                                  -0.00049, 0.0005,  std::numeric_limits<double>::max()};
    std::mt19937_64 random(20261223);
    for (int i = 0; i < 5000; ++i) {
        const std::uint64_t bits = random();
        double value = 0.0;
        std::memcpy(&value, &bits, sizeof value);
        values.push_back(value);
        values.push_back(std::ldexp(static_cast<double>(bits % 2000001) - 1e6, -(i % 40)));
    }
    return values;
}

}  // namespace

TEST_CASE("exactText and shortNumber write what printf's %.17g and %.10g write", "[core]") {
    for (const double v : testValues()) {
        INFO(printed("%.17g", 17, v));
        CHECK(exactText(v) == printed("%.*g", 17, v));
        CHECK(shortNumber(v) == printed("%.*g", 10, v));
        CHECK(shortNumber(v, 12) == printed("%.*g", 12, v));
    }
}

TEST_CASE("fixedNumber writes what printf's %.*f writes", "[core]") {
    for (const double v : testValues()) {
        for (const int decimals : {0, 1, 3, 6}) {
            INFO(printed("%.17g", 17, v) << " with " << decimals << " decimals");
            CHECK(fixedNumber(v, decimals) == printed("%.*f", decimals, v));
        }
    }
}

TEST_CASE("the -0 rule drops the sign of a number that reads as zero, only then", "[core]") {
    CHECK(exactNumber(-0.0, "x") == "-0");
    CHECK(exactNumber(-0.0, "x", NegativeZero::AsZero) == "0");
    CHECK(exactNumber(-1e-300, "x", NegativeZero::AsZero) == "-1e-300");
    CHECK(fixedNumber(-0.04, 1) == "-0.0");
    CHECK(fixedNumber(-0.04, 1, NegativeZero::AsZero) == "0.0");
    CHECK(fixedNumber(-0.0, 3, NegativeZero::AsZero) == "0.000");
    CHECK(fixedNumber(-0.06, 1, NegativeZero::AsZero) == "-0.1");
    CHECK(fixedNumber(-0.0004, 3, NegativeZero::AsZero) == "0.000");
    CHECK(fixedNumber(-0.0006, 3, NegativeZero::AsZero) == "-0.001");
    std::string text = "x=";
    appendExactNumber(text, -0.0, "x", NegativeZero::AsZero);
    appendFixedNumber(text, -0.001, 2, NegativeZero::AsZero);
    CHECK(text == "x=00.00");
}

TEST_CASE("wholeNumber writes a count's digits while they are exact", "[core]") {
    CHECK(wholeNumber(0.0) == "0");
    CHECK(wholeNumber(24000001.0) == "24000001");
    CHECK(wholeNumber(999999999999999.0) == "999999999999999");
    CHECK(wholeNumber(1e15) == "1e+15");
    CHECK(wholeNumber(2.4e20) == "2.4e+20");
}

TEST_CASE("vectorText writes three components in brackets", "[core]") {
    struct V {
        double x, y, z;
    };
    CHECK(vectorText(V{1.0, -0.5, 1.0 / 3}, [](double c) { return shortNumber(c); }) ==
          "[1, -0.5, 0.3333333333]");
    CHECK(vectorText(V{0.0, 2.0, -0.0004}, [](double c) {
              return fixedNumber(c, 3, NegativeZero::AsZero);
          }) == "[0.000, 2.000, 0.000]");
}

TEST_CASE("exactNumber refuses a non-finite number and names where it was going", "[core]") {
    try {
        (void)exactNumber(-std::numeric_limits<double>::infinity(), "a test file");
        FAIL("no exception");
    } catch (const InternalError& e) {
        CHECK(std::string(e.what()) ==
              "a non-finite number (-inf) was about to be written into a test file; the path's "
              "checks should have refused its input");
    }
}
