#include "path/timing_summary.h"

#include <algorithm>
#include <ostream>
#include <string>

#include "core/number_format.h"
#include "path/easing.h"
#include "path/sampling.h"
#include "path/speed_ramps.h"

namespace flypath {

double peakLinearSpeed(const CameraPath& path, int samples) {
    using Side = OrientationTrack::Side;
    // The speed does not depend on the orientation mode; slerp builds for any keys.
    const PathSampler sampler(path, OrientationMode::Slerp);
    const std::vector<double> keys = sampler.keyTimes();
    double peak = 0.0;
    for (std::size_t i = 0; i + 1 < keys.size(); ++i) {
        for (int j = 0; j <= samples; ++j) {
            const double t = keys[i] + (keys[i + 1] - keys[i]) * j / samples;
            const Side side = j == 0 ? Side::After : j == samples ? Side::Before : Side::Central;
            peak = std::max(peak, glm::length(sampler.velocity(t, side)));
        }
    }
    return peak;
}

namespace {

std::string easedKeys(const CameraPath& path) {
    std::string text;
    for (std::size_t i = 0; i < path.keys.size(); ++i) {
        const KeyEase& e = path.keys[i].ease;
        if (e.in == 0.0 && e.out == 0.0)
            continue;
        text += text.empty() ? "" : ", ";
        text += "key " + std::to_string(i) + " (";
        text += e.in == e.out ? shortNumber(e.in)
                              : "in " + shortNumber(e.in) + ", out " + shortNumber(e.out);
        text += ")";
    }
    return text;
}

}  // namespace

void printTimingSummary(std::ostream& out, const CameraPath& path, double length) {
    if (hasEasing(path)) {
        CameraPath uneased = path;
        for (Keyframe& k : uneased.keys)
            k.ease = KeyEase{};
        out << "easing: " << easedKeys(path) << "; peak speed "
            << fixedNumber(peakLinearSpeed(path), 3) << " units/s ("
            << fixedNumber(peakLinearSpeed(uneased), 3) << " without)\n";
    }
    if (path.speed == SpeedMode::Constant &&
        (path.ramps.accelerate > 0.0 || path.ramps.decelerate > 0.0)) {
        const double duration = path.keys.back().time - path.keys.front().time;
        out << "speed ramps: accelerate " << fixedNumber(path.ramps.accelerate, 3)
            << " s, decelerate " << fixedNumber(path.ramps.decelerate, 3) << " s; cruise speed "
            << fixedNumber(cruiseSpeed(length, duration, path.ramps), 3) << " units/s ("
            << fixedNumber(length / duration, 3) << " without ramps)\n";
    }
}

}  // namespace flypath
