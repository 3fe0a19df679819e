#include "cli/cli.h"

#include <cctype>
#include <cmath>
#include <cstdlib>
#include <optional>
#include <sstream>
#include <string>

namespace flypath::cli {

namespace {

/// The number `text` spells, all of it, or nothing.
std::optional<double> parseNumber(const std::string& text) {
    if (text.empty() || std::isspace(static_cast<unsigned char>(text.front())))
        return std::nullopt;
    char* end = nullptr;
    const double value = std::strtod(text.c_str(), &end);
    if (end != text.c_str() + text.size())
        return std::nullopt;
    return value;
}

/// At most 40 characters of what the user typed, for messages.
std::string shown(const std::string& text) {
    return "'" + (text.size() > 40 ? text.substr(0, 40) + "..." : text) + "'";
}

std::string formatSeconds(double seconds) {
    std::ostringstream out;
    out << seconds;
    return out.str();
}

}  // namespace

CLI::Validator wholeNumberFrom(long long min, long long max) {
    const std::string range =
        "a whole number from " + std::to_string(min) + " to " + std::to_string(max);
    return CLI::Validator(
        [min, max, range](std::string& text) -> std::string {
            const std::optional<double> value = parseNumber(text);
            if (!value || std::floor(*value) != *value || *value < static_cast<double>(min) ||
                *value > static_cast<double>(max)) {
                return "expected " + range + ", got " + shown(text);
            }
            return "";
        },
        "INT " + std::to_string(min) + ".." + std::to_string(max));
}

CLI::Validator positiveFiniteNumber() {
    return CLI::Validator(
        [](std::string& text) -> std::string {
            const std::optional<double> value = parseNumber(text);
            if (!value || !std::isfinite(*value) || !(*value > 0.0))
                return "expected a number greater than 0, got " + shown(text);
            return "";
        },
        "NUMBER > 0");
}

CLI::Validator secondsUpTo(double max) {
    const std::string range = "0 to " + formatSeconds(max) + " seconds";
    return CLI::Validator(
        [max, range](std::string& text) -> std::string {
            const std::optional<double> value = parseNumber(text);
            if (!value || !std::isfinite(*value) || *value < 0.0 || *value > max)
                return "expected " + range + ", got " + shown(text);
            return "";
        },
        "SECONDS 0.." + formatSeconds(max));
}

std::vector<std::string> splitCommaSeparated(const std::string& text) {
    std::vector<std::string> items;
    std::size_t start = 0;
    while (true) {
        const std::size_t comma = text.find(',', start);
        items.push_back(text.substr(start, comma - start));
        if (comma == std::string::npos)
            return items;
        start = comma + 1;
    }
}

CLI::Validator commaSeparatedItems() {
    return CLI::Validator(
        [](std::string& text) -> std::string {
            for (const std::string& item : splitCommaSeparated(text)) {
                if (item.empty())
                    return "expected names separated by single commas, got " + shown(text);
            }
            return "";
        },
        "");
}

CLI::Validator nonEmptyText() {
    return CLI::Validator(
        [](std::string& text) -> std::string {
            if (text.empty())
                return "is empty (leave the option out for its default)";
            return "";
        },
        "");
}

CLI::Option* addOrientationOption(CLI::App& cmd, std::optional<OrientationMode>& mode,
                                  const std::string& help) {
    return addChoiceOption(cmd, "--orientation", mode, orientationModeNames(), help);
}

const EnumNames<std::optional<ProgressStyle>>& progressNames() {
    static const EnumNames<std::optional<ProgressStyle>> names{{std::nullopt, "auto"},
                                                               {ProgressStyle::Bar, "bar"},
                                                               {ProgressStyle::Lines, "lines"},
                                                               {ProgressStyle::Quiet, "none"}};
    return names;
}

}  // namespace flypath::cli
