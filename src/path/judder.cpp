#include "path/judder.h"

#include <algorithm>
#include <cmath>
#include <ostream>
#include <string>

#include "core/number_format.h"
#include "core/parallel_tasks.h"
#include "core/usable_cpus.h"
#include "path/path_checks.h"
#include "path/segment_peak.h"

namespace flypath {

namespace {

/// Segments a thread takes at a time, as check's table takes them.
constexpr std::size_t kChunkSegments = 256;

/// "key 2 (line 20) -> key 3 (line 24)", or one key's segment.
std::string describeKeys(const CameraPath& path, std::size_t first, std::size_t last) {
    return describeKey(path, first) + " to " + describeKey(path, last + 1);
}

/// Crossing times past this many seconds are one cell, "> 100000": a camera that barely
/// turns (squad's tangents near a key that turns 0.01 degrees) would otherwise print a
/// number wider than its column.
constexpr double kLongestCrossingShown = 100000.0;

/// The seconds a frame width takes at `widthsPerSecond`, as a table cell.
std::string crossingText(double widthsPerSecond) {
    if (!(widthsPerSecond > 0.0))
        return "-";
    const double seconds = 1.0 / widthsPerSecond;
    return seconds <= kLongestCrossingShown ? fixedNumber(seconds, 2)
                                            : "> " + shortNumber(kLongestCrossingShown);
}

}  // namespace

double judderLimitWidthsPerSecond(double fps) {
    return fps / (JudderRule::referenceFps * JudderRule::crossingSeconds);
}

double screenWidthsPerSecond(const PathSampler& sampler, double time, OrientationTrack::Side side) {
    const Pose pose = sampler.poseAt(time);
    const Vec3 view = rotate(pose.orientation, Vec3(0.0, 0.0, 1.0));
    const Vec3 omega = sampler.angularVelocity(time, side);
    const Vec3 across = omega - glm::dot(omega, view) * view;
    return degrees(glm::length(across)) / pose.fov;
}

double PathJudder::peakWidthsPerSecond() const {
    double peak = 0.0;
    for (const SegmentJudder& s : segments)
        peak = std::max(peak, s.peakWidthsPerSecond);
    return peak;
}

PathJudder measureJudder(const PathSampler& sampler, std::optional<int> samples) {
    const CameraPath& path = sampler.path();
    PathJudder judder;
    judder.mode = sampler.mode();
    judder.fps = path.fps;
    judder.width = path.width;
    judder.limitWidthsPerSecond = judderLimitWidthsPerSecond(path.fps);
    const std::vector<double> keyTimes = sampler.keyTimes();
    judder.segments.resize(keyTimes.size() - 1);
    const int even = samples.value_or(defaultPeakSamples(path));
    const SegmentQuantity speed = [&sampler](double t, OrientationTrack::Side side) {
        return screenWidthsPerSecond(sampler, t, side);
    };
    const std::size_t chunks = (judder.segments.size() + kChunkSegments - 1) / kChunkSegments;
    // Each task writes only its own segments: the figures do not depend on the threads.
    runTasks(chunks, usableCpuCount(), [&](std::size_t chunk) {
        const std::size_t begin = chunk * kChunkSegments;
        const std::size_t end = std::min(begin + kChunkSegments, judder.segments.size());
        std::vector<double> scratch;
        for (std::size_t i = begin; i < end; ++i) {
            const SegmentPeak peak =
                segmentPeak(speed, keyTimes[i], keyTimes[i + 1], even, scratch);
            judder.segments[i] = {peak.value, peak.time};
        }
    });
    return judder;
}

void printJudderTable(std::ostream& out, const CameraPath& path, const PathJudder& judder) {
    out << "\non-screen speed of distant objects at the picture's centre under "
        << toString(judder.mode) << ", per segment\n(judder's rule of thumb at "
        << shortNumber(path.fps, 6) << " fps and " << path.width << " px: at most "
        << fixedNumber(judder.limitWidthsPerSecond, 3) << " picture widths/s, "
        << fixedNumber(judder.pixelsPerFrame(judder.limitWidthsPerSecond), 2) << " px/frame)\n";
    out << "keys     " << padLeft("widths/s", 10) << padLeft("px/frame", 10)
        << padLeft("crossing s", 12) << "\n";
    std::string row;
    for (std::size_t i = 0; i < judder.segments.size(); ++i) {
        const SegmentJudder& s = judder.segments[i];
        row = std::to_string(i) + " -> " + std::to_string(i + 1);
        row.append(row.size() < 9 ? 9 - row.size() : 0, ' ');
        row += padLeft(fixedNumber(s.peakWidthsPerSecond, 3), 10);
        row += padLeft(fixedNumber(judder.pixelsPerFrame(s.peakWidthsPerSecond), 2), 10);
        row += padLeft(crossingText(s.peakWidthsPerSecond), 12);
        row += judder.overLimit(s) ? "  judder\n" : "\n";
        out << row;
    }
    out << "(crossing s: how long a distant object takes to cross the frame at the peak; the "
           "rule\nasks for "
        << shortNumber(JudderRule::crossingSeconds) << " s or more at "
        << shortNumber(JudderRule::referenceFps)
        << " fps with a 180-degree shutter: docs/motion-limits.md)\n";
}

std::vector<Diagnostic> judderWarnings(const CameraPath& path, const PathJudder& judder) {
    std::vector<Diagnostic> warnings;
    const double limit = judder.limitWidthsPerSecond;
    for (std::size_t first = 0; first < judder.segments.size();) {
        if (!judder.overLimit(judder.segments[first])) {
            ++first;
            continue;
        }
        std::size_t last = first;
        std::size_t fastest = first;
        while (last + 1 < judder.segments.size() && judder.overLimit(judder.segments[last + 1])) {
            ++last;
            if (judder.segments[last].peakWidthsPerSecond >
                judder.segments[fastest].peakWidthsPerSecond)
                fastest = last;
        }
        const SegmentJudder& peak = judder.segments[fastest];
        const double speed = peak.peakWidthsPerSecond;
        Diagnostic d;
        d.severity = Severity::Warning;
        d.where = path.keys[first].where;
        d.message =
            "judder: " + describeKeys(path, first, last) + " under " +
            std::string(toString(judder.mode)) +
            ": distant objects cross the picture's centre at up to " + fixedNumber(speed, 3) +
            " picture widths/s (" + fixedNumber(judder.pixelsPerFrame(speed), 2) + " px/frame at " +
            std::to_string(path.width) + " px and " + shortNumber(path.fps, 6) +
            " fps: a frame width in " + crossingText(speed) + " s) at " +
            fixedNumber(peak.peakTime, 3) + " s, over the rule of thumb of " +
            fixedNumber(limit, 3) + " widths/s (" + fixedNumber(judder.pixelsPerFrame(limit), 2) +
            " px/frame: a frame width in " + shortNumber(JudderRule::crossingSeconds) + " s at " +
            shortNumber(JudderRule::referenceFps) +
            " fps, for a 180-degree shutter). What helps: motion blur (a longer "
            "shutter), a higher fps (the limit grows with it), or a slower pan (" +
            fixedNumber(speed / limit, 1) + " times the time at the fastest)";
        warnings.push_back(std::move(d));
        first = last + 1;
    }
    return warnings;
}

}  // namespace flypath
