#include "cli/cli.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <optional>
#include <string>

#include "core/number_format.h"
#include "path/lens.h"
#include "path/suggest.h"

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
    return shortNumber(seconds, 6);  // as iostream writes it by default
}

}  // namespace

CLI::Validator choiceValidator(const std::vector<std::string>& names) {
    std::string description = "{";
    for (const std::string& name : names)
        description += (description.size() > 1 ? "," : "") + name;
    description += "}";
    return CLI::Validator(
        [names](std::string& text) -> std::string {
            if (std::find(names.begin(), names.end(), text) != names.end())
                return "";
            const std::string match = closestMatch(text, names);
            return "unknown value " + shown(text) +
                   (match.empty() ? "" : "; did you mean '" + match + "'?") +
                   " Allowed: " + joinNames(names);
        },
        description);
}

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

/// `--progress`: no value (auto) lets the command pick a bar on a terminal, else lines.
const EnumNames<std::optional<ProgressStyle>>& progressNames() {
    static const EnumNames<std::optional<ProgressStyle>> names{{std::nullopt, "auto"},
                                                               {ProgressStyle::Bar, "bar"},
                                                               {ProgressStyle::Lines, "lines"},
                                                               {ProgressStyle::Quiet, "none"}};
    return names;
}

void addVerbosityFlags(CLI::App& cmd, Verbosity& verbosity) {
    CLI::Option* quiet = cmd.add_flag_callback(
        "-q,--quiet", [&verbosity] { verbosity = Verbosity::Quiet; },
        "Print only errors and the command's results (no progress, warnings or notes)");
    CLI::Option* verbose = cmd.add_flag_callback(
        "-v,--verbose", [&verbosity] { verbosity = Verbosity::Verbose; },
        "Print more: a line per frame while rendering, every mode's column in check");
    quiet->excludes(verbose);
}

CLI::Option* addProgressOption(CLI::App& cmd, std::optional<ProgressStyle>& progress) {
    return addChoiceOption(
        cmd, "--progress", progress, progressNames(),
        "auto (a bar on a terminal, else one line per frame), bar, lines or none");
}

CLI::Option* addThreadsOption(CLI::App& cmd, int& threads) {
    return cmd
        .add_option("--threads", threads,
                    "Render threads per renderer process (povray +WT, blender -t); at most the "
                    "CPUs flypath may use")
        ->check(wholeNumberFrom(1))
        ->capture_default_str();
}

CLI::Option* addCrfOption(CLI::App& cmd, int& crf) {
    return cmd
        .add_option("--crf", crf,
                    "The MP4's H.264 quality, 0 (lossless) to 51 (worst); ffmpeg's -crf")
        ->check(wholeNumberFrom(0, 51))
        ->capture_default_str();
}

void addLimitOptions(CLI::App& cmd, ComfortLimits& limits) {
    const struct {
        const char* flag;
        std::optional<double> ComfortLimits::*target;
        const char* help;
    } options[] = {
        {"--max-angular-speed", &ComfortLimits::angularSpeed,
         "Limit on the camera's angular speed, deg/s (overrides the path file's limits:)"},
        {"--max-angular-accel", &ComfortLimits::angularAcceleration,
         "Limit on its angular acceleration, deg/s^2"},
        {"--max-speed", &ComfortLimits::speed, "Limit on its speed, scene units/s"},
        {"--max-accel", &ComfortLimits::acceleration, "Limit on its acceleration, units/s^2"},
    };
    for (const auto& o : options) {
        cmd.add_option_function<double>(
               o.flag, [&limits, target = o.target](double v) { limits.*target = v; }, o.help)
            ->check(positiveFiniteNumber())
            ->type_name("NUMBER");
    }
}

void addClearanceOptions(CLI::App& cmd, ClearanceCheckOptions& clearance, const std::string& what) {
    cmd.add_option("--clearance", clearance.limit,
                   "Also measure the camera's distance to the scene's surfaces at every frame "
                   "and between frames, through the scene's renderer: POV-Ray (its declared "
                   "flypath_geometry) or Blender (scene.ray_cast, naming the nearest object); " +
                       what)
        ->check(positiveFiniteNumber());
    cmd.add_option("--clearance-steps", clearance.steps,
                   "Points probed between consecutive frames (default 4)")
        ->check(CLI::Range(0, 100));
    cmd.add_option("--clearance-csv", clearance.csvFile,
                   "Write every probed point's frame,time,distance,inside to this CSV")
        ->check(nonEmptyText());
}

std::optional<ClearanceCheckOptions> clearanceRequested(const CLI::App& cmd,
                                                        const ClearanceCheckOptions& clearance,
                                                        Verbosity verbosity) {
    if (cmd.count("--clearance") == 0) {
        if (cmd.count("--clearance-steps") > 0 || cmd.count("--clearance-csv") > 0)
            throw CLI::ValidationError("--clearance-steps and --clearance-csv",
                                       "need --clearance D");
        return std::nullopt;
    }
    ClearanceCheckOptions requested = clearance;
    requested.verbose = verbosity == Verbosity::Verbose;
    return requested;
}

CLI::Option* addTimeoutOption(CLI::App& cmd, double& seconds) {
    return cmd
        .add_option("--timeout", seconds,
                    "Seconds one frame may take before it is stopped (0: no limit)")
        ->check(secondsUpTo(1e6))
        ->capture_default_str();
}

CLI::Option* addPovrayOption(CLI::App& cmd, std::string& program) {
    return cmd.add_option("--povray", program, "The povray program: a name on PATH or a path")
        ->capture_default_str();
}

CLI::Option* addDofSamplesOption(CLI::App& cmd, std::optional<int>& samples) {
    return cmd
        .add_option("--dof-samples", samples,
                    "Rays per pixel through the lens of a path with f_stop (POV-Ray's "
                    "blur_samples; the least samples of Blender's eevee and cycles), overriding "
                    "the path's dof_samples")
        ->check(CLI::Range(1, LensLimits::maxSamples));
}

CLI::Option* addKeepGoingFlag(CLI::App& cmd, bool& keepGoing) {
    return cmd.add_flag("--keep-going", keepGoing,
                        "Render every frame even when the first ones all fail with the same error "
                        "in the scene (by default the run stops after 3 and reports it once)");
}

CLI::Option* addBlenderOption(CLI::App& cmd, std::string& program) {
    return cmd.add_option("--blender", program, "The Blender program, for a .blend scene")
        ->capture_default_str();
}

CLI::Option* addRendererChoiceOption(CLI::App& cmd, std::optional<Renderer>& renderer) {
    return addChoiceOption(cmd, "--renderer", renderer, rendererNames(),
                           "povray or blender, for a path whose scene names both (default: the "
                           "one it names, POV-Ray when both)");
}

void addRendererOptions(CLI::App& cmd, std::optional<Renderer>& renderer,
                        BlenderRenderOptions& blender) {
    addRendererChoiceOption(cmd, renderer);
    addBlenderOption(cmd, blender.program);
    addChoiceOption(cmd, "--engine", blender.engine, blenderEngineNames(),
                    "Blender's render engine");
    cmd.add_option("--samples", blender.samples, "Render samples for eevee and cycles")
        ->check(wholeNumberFrom(1))
        ->capture_default_str();
}

CLI::Option* addStartNumberOption(CLI::App& cmd, int& startNumber) {
    return cmd
        .add_option("--start-number", startNumber,
                    "The number in the file name of frame 0 (frame_0001.png with 1), for tools "
                    "that count from 1; --frames still counts from 0")
        ->check(wholeNumberFrom(0))
        ->capture_default_str();
}

CLI::Option* addFramesOption(CLI::App& cmd, std::string& spec, const std::string& what) {
    return cmd
        .add_option("--frames", spec, what + ", 0-based and inclusive: 0-99, 0-99x2, 5,9,20-30")
        ->check(nonEmptyText());
}

}  // namespace flypath::cli
