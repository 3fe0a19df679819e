#include "core/exact_number.h"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <system_error>
#include <vector>

namespace flypath {

void appendExactNumber(std::string& text, double value, const char* destination) {
    char buffer[32];
    if (!std::isfinite(value)) {
        std::snprintf(buffer, sizeof buffer, "%.17g", value);
        throw NonFiniteOutput(std::string("a non-finite number (") + buffer +
                              ") was about to be written into " + destination +
                              "; the path's checks should have refused its input");
    }
    // C++17 defines this to_chars as printf's "%.17g"; it is several times
    // faster than glibc's snprintf, which led `sample`'s profile (ten numbers a
    // frame). tests/exact_number_test.cpp compares the two.
    const std::to_chars_result end =
        std::to_chars(buffer, buffer + sizeof buffer, value, std::chars_format::general, 17);
    text.append(buffer, end.ptr);
}

void appendFixedNumber(std::string& text, double value, int decimals) {
    // C++17 defines this to_chars as printf's "%.*f" too (tests/exact_number_test.cpp
    // compares the two); printf is left the numbers to_chars will not write here: nan
    // and infinity (whose sign printf shows its own way), and the longest ones.
    char buffer[64];
    if (std::isfinite(value)) {
        const std::to_chars_result end = std::to_chars(buffer, buffer + sizeof buffer, value,
                                                       std::chars_format::fixed, decimals);
        if (end.ec == std::errc()) {
            text.append(buffer, end.ptr);
            return;
        }
    }
    std::vector<char> wide(400);
    std::snprintf(wide.data(), wide.size(), "%.*f", decimals, value);
    text.append(wide.data());
}

std::string exactNumber(double value, const char* destination) {
    std::string text;
    appendExactNumber(text, value, destination);
    return text;
}

}  // namespace flypath
