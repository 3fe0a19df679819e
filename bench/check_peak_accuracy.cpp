// How close check's peak angular speed (buildPathReport: 9 even samples a
// segment, then a few parabolic steps) comes to a dense reference (8,193 even
// samples), beside the 257 even samples check took before (issue 12).
// Usage: check_peak_accuracy [--samples N] PATH.yaml... (N: buildPathReport's
// even samples a segment; by default check's own choice).
// Prints, per file, how many segment-and-mode figures differ from the old ones
// as check prints them (%.1f), how many of those are farther from the reference
// than the old figure, and the largest errors of each.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <optional>

#include "path/path_file.h"
#include "path/path_report.h"
#include "path/sampling.h"

using namespace flypath;

namespace {

/// The largest of `samples` + 1 even samples, key ends one-sided: check's
/// estimate before, at 256.
double evenSamplesPeak(const PathSampler& sampler, double start, double end, int samples) {
    double peak = 0.0;
    for (int j = 0; j <= samples; ++j) {
        const auto side = j == 0         ? OrientationTrack::Side::After
                          : j == samples ? OrientationTrack::Side::Before
                                         : OrientationTrack::Side::Central;
        const double t = start + (end - start) * j / samples;
        peak = std::max(peak, glm::length(sampler.angularVelocity(t, side)));
    }
    return degrees(peak);
}

std::string printed(double v) {
    char text[32];
    std::snprintf(text, sizeof text, "%.1f", v);
    return text;
}

}  // namespace

int main(int argc, char** argv) {
    std::optional<int> samples;
    int first = 1;
    if (argc > 2 && std::strcmp(argv[1], "--samples") == 0) {
        samples = std::atoi(argv[2]);
        first = 3;
    }
    if (argc <= first || (samples && *samples < 1)) {
        std::fprintf(stderr, "usage: check_peak_accuracy [--samples N] PATH.yaml...\n");
        return 2;
    }
    std::printf(
        "| path | figures | printed differently | of those farther from the reference | "
        "largest error now | largest error before |\n| --- | --- | --- | --- | --- | --- "
        "|\n");
    for (int a = first; a < argc; ++a) {
        const CameraPath path = loadPathFileOrThrow(argv[a]);
        const PathReport now = buildPathReport(path, samples);
        const std::vector<double> keyTimes = PathSampler(path, now.modes.front()).keyTimes();
        long figures = 0, differ = 0, worse = 0;
        double errorNow = 0.0, errorBefore = 0.0;
        for (std::size_t m = 0; m < now.modes.size(); ++m) {
            const PathSampler sampler(path, now.modes[m]);
            for (std::size_t i = 0; i < now.segments.size(); ++i) {
                const double before = evenSamplesPeak(sampler, keyTimes[i], keyTimes[i + 1], 256);
                const double fast = now.segments[i].peakDegreesPerSecond[m];
                const double dense = evenSamplesPeak(sampler, keyTimes[i], keyTimes[i + 1], 8192);
                ++figures;
                errorNow = std::max(errorNow, std::fabs(fast - dense));
                errorBefore = std::max(errorBefore, std::fabs(before - dense));
                if (printed(fast) != printed(before)) {
                    ++differ;
                    if (std::fabs(fast - dense) > std::fabs(before - dense))
                        ++worse;
                }
            }
        }
        std::printf("| %s | %ld | %ld | %ld | %.3g deg/s | %.3g deg/s |\n", argv[a], figures,
                    differ, worse, errorNow, errorBefore);
    }
    return 0;
}
