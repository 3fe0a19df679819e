#include "path/clearance.h"

#include <algorithm>
#include <cmath>
#include <ostream>

#include "core/number_format.h"
#include "core/quoting.h"
#include "path/path_checks.h"
#include "path/sampling.h"

namespace flypath {

std::vector<ClearancePoint> clearancePoints(const CameraPath& path, int steps) {
    const PathSampler sampler(path, path.orientation);
    const int frames = sampler.frameCount();
    const double t0 = path.keys.front().time;
    const std::size_t perFrame = static_cast<std::size_t>(steps) + 1;
    const std::size_t count = (static_cast<std::size_t>(frames) - 1) * perFrame + 1;
    std::vector<ClearancePoint> points;
    points.reserve(count);
    for (std::size_t j = 0; j < count; ++j) {
        ClearancePoint p;
        p.index = j;
        // Frames land exactly on frameTime(path, i): i / fps, not (i * perFrame) / (fps *
        // perFrame).
        const std::size_t frame = j / perFrame, step = j % perFrame;
        p.frame =
            static_cast<double>(frame) + static_cast<double>(step) / static_cast<double>(perFrame);
        p.time = step == 0 ? frameTime(path, static_cast<int>(frame)) : t0 + p.frame / path.fps;
        p.position = sampler.poseAt(p.time).position;
        points.push_back(p);
    }
    return points;
}

std::vector<std::vector<ClearancePoint>> splitClearancePoints(
    const std::vector<ClearancePoint>& points, std::size_t count) {
    count = std::max<std::size_t>(1, std::min(count, points.size()));
    std::vector<std::vector<ClearancePoint>> runs(count);
    for (std::size_t c = 0; c < count; ++c) {
        const std::size_t begin = points.size() * c / count;
        const std::size_t end = points.size() * (c + 1) / count;
        runs[c].assign(points.begin() + static_cast<std::ptrdiff_t>(begin),
                       points.begin() + static_cast<std::ptrdiff_t>(end));
    }
    return runs;
}

std::vector<ClearanceSample> unmeasuredSamples(const std::vector<ClearancePoint>& points) {
    std::vector<ClearanceSample> samples(points.size());
    for (std::size_t i = 0; i < points.size(); ++i)
        samples[i].point = points[i];
    return samples;
}

namespace {

/// The index of the key that starts the segment holding `time` (the last key reached at
/// or before it), and of the key that ends the segment holding `until`.
std::pair<std::size_t, std::size_t> segmentKeys(const std::vector<double>& keyTimes, double time,
                                                double until) {
    const auto after = std::upper_bound(keyTimes.begin(), keyTimes.end(), time);
    const std::size_t first =
        after == keyTimes.begin() ? 0 : static_cast<std::size_t>(after - keyTimes.begin()) - 1;
    const auto end = std::lower_bound(keyTimes.begin(), keyTimes.end(), until);
    std::size_t last = end == keyTimes.end() ? keyTimes.size() - 1
                                             : static_cast<std::size_t>(end - keyTimes.begin());
    last = std::max(last, std::min(first + 1, keyTimes.size() - 1));
    return {first, last};
}

bool below(const ClearanceSample& s, double limit) {
    return s.inside || s.distance < limit;
}

}  // namespace

std::vector<ClearanceRun> clearanceRuns(const CameraPath& path,
                                        const std::vector<ClearanceSample>& samples, double limit) {
    const std::vector<double> keyTimes = PathSampler(path, path.orientation).keyTimes();
    std::vector<ClearanceRun> runs;
    for (std::size_t i = 0; i < samples.size();) {
        if (!below(samples[i], limit)) {
            ++i;
            continue;
        }
        ClearanceRun run;
        run.first = run.nearest = i;
        while (i < samples.size() && below(samples[i], limit)) {
            run.inside = run.inside || samples[i].inside;
            if (samples[i].distance < samples[run.nearest].distance)
                run.nearest = i;
            run.last = i++;
        }
        run.firstFrame = static_cast<int>(std::floor(samples[run.first].point.frame));
        run.lastFrame = static_cast<int>(std::ceil(samples[run.last].point.frame));
        std::tie(run.firstKey, run.lastKey) =
            segmentKeys(keyTimes, samples[run.first].point.time, samples[run.last].point.time);
        runs.push_back(run);
    }
    return runs;
}

void printClearanceReport(std::ostream& out, const CameraPath& path,
                          const std::vector<ClearanceSample>& samples,
                          const std::vector<ClearanceRun>& runs, double limit, int steps) {
    for (const ClearanceRun& run : runs) {
        const ClearanceSample& nearest = samples[run.nearest];
        out << path.file.string() << ": clearance below " << shortNumber(limit) << ": frames "
            << run.firstFrame << "-" << run.lastFrame << " ("
            << fixedNumber(samples[run.first].point.time, 3) << "-"
            << fixedNumber(samples[run.last].point.time, 3) << " s): ";
        if (run.inside)
            out << "inside an object";
        else
            out << "nearest surface " << fixedNumber(nearest.distance, 4) << " at frame "
                << shortNumber(nearest.point.frame, 6) << " (" << fixedNumber(nearest.point.time, 3)
                << " s)";
        // A name is any bytes (a .blend holds quotes and newlines): as is when printable
        // ASCII, else as a quoted literal, so that it never breaks the line.
        if (!nearest.object.empty())
            out << ", nearest: " << commentName(nearest.object);
        out << "; between " << describeKey(path, run.firstKey) << " and "
            << describeKey(path, run.lastKey) << " of " << path.file.string() << "\n";
    }
    double smallest = INFINITY;
    bool inside = false;
    for (const ClearanceSample& s : samples) {
        smallest = std::min(smallest, s.distance);
        inside = inside || s.inside;
    }
    out << "clearance: " << samples.size() << " points (every frame and " << steps
        << " between), nearest surface "
        << (std::isfinite(smallest) ? fixedNumber(smallest, 4) : std::string("none in reach"))
        << (inside ? ", inside an object at some" : "") << "; "
        << (runs.empty() ? "no frame below " + shortNumber(limit)
                         : std::to_string(runs.size()) + (runs.size() == 1 ? " run" : " runs") +
                               " below " + shortNumber(limit))
        << "\n";
}

std::string clearanceCsv(const std::vector<ClearanceSample>& samples) {
    std::string csv = "frame,time,distance,inside\n";
    for (const ClearanceSample& s : samples) {
        csv += exactNumber(s.point.frame, "clearance.csv") + "," +
               exactNumber(s.point.time, "clearance.csv") + "," +
               (std::isfinite(s.distance) ? exactNumber(s.distance, "clearance.csv")
                                          : std::string("inf")) +
               "," + (s.inside ? "1" : "0") + "\n";
    }
    return csv;
}

}  // namespace flypath
