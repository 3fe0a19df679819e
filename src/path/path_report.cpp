#include "path/path_report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <ostream>
#include <string>

#include "path/sampling.h"

namespace flypath {

namespace {

/// Even samples a segment. Under `speed: constant` the pace along the curve
/// makes peaks too narrow for 8 (bench/check_peak_accuracy.cpp found errors
/// of 27 deg/s on a generated path), so it keeps the 256 check always took.
constexpr int kKeyedSpeedSamples = 8;
constexpr int kConstantSpeedSamples = 256;

/// Parabolic steps after the even samples. Three bring the peaks of every
/// shipped path and of a generated 2,000-key one within 1e-4 deg/s of 8,193
/// even samples (bench/check_peak_accuracy.cpp; docs/benchmarks.md).
constexpr int kParabolicSteps = 3;

/// Three times x0 < x1 < x2 around a maximum (f1 >= f0, f2) and their speeds.
struct Bracket {
    double x0, x1, x2;
    double f0, f1, f2;

    /// The next time to try: the vertex of the parabola through the three
    /// points, or the middle of the wider half when it falls outside.
    double next() const {
        const double a = (x1 - x0) * (f1 - f2);
        const double b = (x1 - x2) * (f1 - f0);
        double x = a != b ? x1 - 0.5 * ((x1 - x0) * a - (x1 - x2) * b) / (a - b) : x1;
        if (!(x > x0 && x < x2) || x == x1)
            x = x1 - x0 > x2 - x1 ? 0.5 * (x0 + x1) : 0.5 * (x1 + x2);
        return x;
    }

    /// Keeps the three points around the larger of f1 and f at x.
    void take(double x, double f) {
        if (x < x1) {
            if (f > f1) {
                x2 = x1, f2 = f1, x1 = x, f1 = f;
            } else {
                x0 = x, f0 = f;
            }
        } else if (f > f1) {
            x0 = x1, f0 = f1, x1 = x, f1 = f;
        } else {
            x2 = x, f2 = f;
        }
    }
};

/// The fastest angular speed (rad/s) of `sampler` between `start` and `end`:
/// `samples` + 1 evenly spaced times, the key ends one-sided from inside the
/// segment, then parabolic steps around the fastest sample. Every value taken
/// is the speed at some time of the segment, so the peak is never overstated;
/// a second maximum narrower than a sample spacing, away from the fastest
/// sample, can be missed (as 257 even samples missed narrower ones).
double peakAngularSpeed(const PathSampler& sampler, double start, double end, int samples) {
    const auto timeOf = [&](int j) {
        return j == samples ? end : start + (end - start) * j / samples;
    };
    std::vector<double> speeds;
    speeds.reserve(static_cast<std::size_t>(samples) + 1);
    for (int j = 0; j <= samples; ++j) {
        const OrientationTrack::Side side = j == 0         ? OrientationTrack::Side::After
                                            : j == samples ? OrientationTrack::Side::Before
                                                           : OrientationTrack::Side::Central;
        speeds.push_back(glm::length(sampler.angularVelocity(timeOf(j), side)));
    }
    const auto fastest =
        static_cast<int>(std::max_element(speeds.begin(), speeds.end()) - speeds.begin());
    double peak = speeds[static_cast<std::size_t>(fastest)];
    const auto speedAt = [&](double t) {
        const double speed = glm::length(sampler.angularVelocity(t));
        peak = std::max(peak, speed);
        return speed;
    };
    const auto at = [&](int j) { return speeds[static_cast<std::size_t>(j)]; };
    Bracket bracket{};
    if (fastest == 0 || fastest == samples) {
        // At a key end: a maximum inside the end interval shows as a middle
        // that rises above both of its ends.
        const int lo = fastest == 0 ? 0 : samples - 1;
        const double middle = 0.5 * (timeOf(lo) + timeOf(lo + 1));
        bracket = {timeOf(lo), middle, timeOf(lo + 1), at(lo), speedAt(middle), at(lo + 1)};
        if (bracket.f1 < bracket.f0 || bracket.f1 < bracket.f2)
            return peak;
    } else {
        bracket = {timeOf(fastest - 1), timeOf(fastest), timeOf(fastest + 1),
                   at(fastest - 1),     at(fastest),     at(fastest + 1)};
    }
    for (int step = 0; step < kParabolicSteps; ++step) {
        const double x = bracket.next();
        bracket.take(x, speedAt(x));
    }
    return peak;
}

}  // namespace

PathReport buildPathReport(const CameraPath& path, std::optional<int> samplesPerSegment) {
    const int samples = samplesPerSegment.value_or(
        path.speed == SpeedMode::Constant ? kConstantSpeedSamples : kKeyedSpeedSamples);
    PathReport report;
    for (OrientationMode mode : allOrientationModes()) {
        if (mode != OrientationMode::LookAt || allKeysHaveLookAt(path))
            report.modes.push_back(mode);
    }
    const PathSampler first(path, report.modes.front());
    const std::vector<double> keyTimes = first.keyTimes();
    report.duration = keyTimes.back() - keyTimes.front();
    report.length = first.pathLength();
    report.frames = frameCount(path);
    report.segments.resize(path.keys.size() - 1);
    for (std::size_t i = 0; i < report.segments.size(); ++i) {
        SegmentReport& segment = report.segments[i];
        segment.fromKey = i;
        segment.start = keyTimes[i];
        segment.duration = keyTimes[i + 1] - keyTimes[i];
        segment.length = first.segmentLength(i);
        segment.rotationDegrees =
            degrees(angleBetween(path.keys[i].orientation, path.keys[i + 1].orientation));
        segment.peakDegreesPerSecond.reserve(report.modes.size());
    }
    // One mode at a time, each sharing the first one's curves: a track is as
    // large as the path, and six at once were most of check's memory.
    for (std::size_t m = 0; m < report.modes.size(); ++m) {
        std::optional<PathSampler> other;
        if (m > 0)
            other.emplace(first, report.modes[m]);
        const PathSampler& sampler = m > 0 ? *other : first;
        for (std::size_t i = 0; i < report.segments.size(); ++i) {
            report.segments[i].peakDegreesPerSecond.push_back(
                degrees(peakAngularSpeed(sampler, keyTimes[i], keyTimes[i + 1], samples)));
        }
    }
    return report;
}

namespace {

std::string cell(const char* format, double value, int width) {
    char text[64];
    std::snprintf(text, sizeof text, format, value);
    std::string s(text);
    if (static_cast<int>(s.size()) < width)
        s.insert(0, static_cast<std::size_t>(width) - s.size(), ' ');
    return s;
}

std::string padRight(std::string s, std::size_t width) {
    if (s.size() < width)
        s.append(width - s.size(), ' ');
    return s;
}

std::string padLeft(std::string s, std::size_t width) {
    if (s.size() < width)
        s.insert(0, width - s.size(), ' ');
    return s;
}

}  // namespace

namespace {

/// The modes `check` shows in its default table, most wanted first: the file's
/// own, the three the README compares, then the rest; nlerp (within a fraction
/// of a degree of slerp) last.
int columnPriority(OrientationMode mode, OrientationMode fileMode) {
    static const OrientationMode order[] = {OrientationMode::Squad,  OrientationMode::Slerp,
                                            OrientationMode::Euler,  OrientationMode::SquadTimed,
                                            OrientationMode::Spline, OrientationMode::Tcb,
                                            OrientationMode::LookAt, OrientationMode::Nlerp};
    if (mode == fileMode)
        return -1;
    for (std::size_t i = 0; i < sizeof order / sizeof order[0]; ++i) {
        if (order[i] == mode)
            return static_cast<int>(i);
    }
    return 100;
}

}  // namespace

void printPathReport(std::ostream& out, const CameraPath& path, const PathReport& report,
                     bool wide) {
    out << path.file.string() << ": " << path.keys.size() << " keys, "
        << cell("%.3f", report.duration, 0) << " s, " << report.frames << " frames at "
        << cell("%g", path.fps, 0) << " fps, " << path.width << "x" << path.height << "\n";
    out << "interpolation: orientation " << toString(path.orientation) << ", position "
        << toString(path.position) << ", speed " << toString(path.speed);
    // euler_order only matters to the file's own mode when that is euler.
    if (path.orientation == OrientationMode::Euler)
        out << ", euler_order " << path.eulerOrder.name();
    out << (path.closed ? ", closed" : "") << "\n";
    out << "scene: " << (path.scene.empty() ? std::string("(none named)") : path.scene.string())
        << "\n";
    out << "path length: " << cell("%.3f", report.length, 0) << "\n\n";

    std::vector<std::string> modeNames;
    for (OrientationMode mode : report.modes) {
        std::string name(toString(mode));
        if (mode == path.orientation)
            name += "*";
        modeNames.push_back(name);
    }
    if (wide) {
        std::string header = padRight("segment", 9) + padRight("keys", 10) + padLeft("start s", 9) +
                             padLeft("duration s", 12) + padLeft("length", 10) +
                             padLeft("turn deg", 10);
        std::string speedHeader;
        for (const std::string& name : modeNames)
            speedHeader += padLeft(name, 13);
        out << std::string(header.size(), ' ')
            << "  peak angular speed, deg/s (* = the file's mode)\n";
        out << header << speedHeader << "\n";
        for (const SegmentReport& s : report.segments) {
            std::string row =
                padRight(std::to_string(s.fromKey), 9) +
                padRight(std::to_string(s.fromKey) + " -> " + std::to_string(s.fromKey + 1), 10) +
                cell("%.3f", s.start, 9) + cell("%.3f", s.duration, 12) +
                cell("%.3f", s.length, 10) + cell("%.1f", s.rotationDegrees, 10);
            for (double peak : s.peakDegreesPerSecond)
                row += cell("%.1f", peak, 13);
            out << row << "\n";
        }
        return;
    }

    // The default table fits kCheckTableColumns: mode columns as narrow as their
    // names allow, added by priority while they fit, shown in the usual order.
    const std::string header = padRight("keys", 9) + padLeft("start s", 9) + padLeft("dur s", 9) +
                               padLeft("length", 10) + padLeft("turn deg", 9);
    std::vector<std::size_t> byPriority(report.modes.size());
    for (std::size_t i = 0; i < byPriority.size(); ++i)
        byPriority[i] = i;
    std::stable_sort(byPriority.begin(), byPriority.end(), [&](std::size_t a, std::size_t b) {
        return columnPriority(report.modes[a], path.orientation) <
               columnPriority(report.modes[b], path.orientation);
    });
    std::vector<bool> shown(report.modes.size(), false);
    std::size_t width = header.size();
    std::vector<std::string> hidden;
    for (const std::size_t i : byPriority) {
        const std::size_t column = std::max<std::size_t>(modeNames[i].size() + 2, 8);
        if (width + column <= kCheckTableColumns) {
            shown[i] = true;
            width += column;
        } else {
            hidden.push_back(std::string(toString(report.modes[i])));
        }
    }
    std::string speedHeader;
    for (std::size_t i = 0; i < modeNames.size(); ++i) {
        if (shown[i])
            speedHeader += padLeft(modeNames[i], std::max<std::size_t>(modeNames[i].size() + 2, 8));
    }
    out << std::string(header.size(), ' ') << "  peak angular speed, deg/s (* = the file's mode)\n";
    out << header << speedHeader << "\n";
    for (const SegmentReport& s : report.segments) {
        std::string row =
            padRight(std::to_string(s.fromKey) + " -> " + std::to_string(s.fromKey + 1), 9) +
            cell("%.3f", s.start, 9) + cell("%.3f", s.duration, 9) + cell("%.3f", s.length, 10) +
            cell("%.1f", s.rotationDegrees, 9);
        for (std::size_t i = 0; i < s.peakDegreesPerSecond.size(); ++i) {
            if (shown[i])
                row += cell("%.1f", s.peakDegreesPerSecond[i],
                            static_cast<int>(std::max<std::size_t>(modeNames[i].size() + 2, 8)));
        }
        out << row << "\n";
    }
    if (!hidden.empty()) {
        std::string names;
        for (const std::string& name : hidden)
            names += (names.empty() ? "" : ", ") + name;
        out << "(not shown to fit " << kCheckTableColumns << " columns: " << names
            << "; --wide shows every mode)\n";
    }
}

}  // namespace flypath
