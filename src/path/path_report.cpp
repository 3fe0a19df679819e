#include "path/path_report.h"

#include <algorithm>
#include <cstdio>
#include <ostream>
#include <string>

#include "path/sampling.h"

namespace flypath {

PathReport buildPathReport(const CameraPath& path, int samplesPerSegment) {
    PathReport report;
    for (OrientationMode mode : allOrientationModes()) {
        if (mode != OrientationMode::LookAt || allKeysHaveLookAt(path))
            report.modes.push_back(mode);
    }
    std::vector<PathSampler> samplers;
    for (OrientationMode mode : report.modes)
        samplers.emplace_back(path, mode);
    const PathSampler& first = samplers.front();
    const std::vector<double> keyTimes = first.keyTimes();
    report.duration = keyTimes.back() - keyTimes.front();
    report.length = first.pathLength();
    report.frames = frameCount(path);
    for (std::size_t i = 0; i + 1 < path.keys.size(); ++i) {
        SegmentReport segment;
        segment.fromKey = i;
        segment.start = keyTimes[i];
        segment.duration = keyTimes[i + 1] - keyTimes[i];
        segment.length = first.segmentLength(i);
        segment.rotationDegrees =
            degrees(angleBetween(path.keys[i].orientation, path.keys[i + 1].orientation));
        for (const PathSampler& sampler : samplers) {
            // Both key ends (one-sided, from inside the segment) and evenly spaced interior
            // points: a peak at a key edge reads in full.
            double peak = 0.0;
            for (int j = 0; j <= samplesPerSegment; ++j) {
                const double t = segment.start + segment.duration * j / samplesPerSegment;
                const OrientationTrack::Side side = j == 0 ? OrientationTrack::Side::After
                                                    : j == samplesPerSegment
                                                        ? OrientationTrack::Side::Before
                                                        : OrientationTrack::Side::Central;
                peak = std::max(peak, glm::length(sampler.angularVelocity(t, side)));
            }
            segment.peakDegreesPerSecond.push_back(degrees(peak));
        }
        report.segments.push_back(std::move(segment));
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
