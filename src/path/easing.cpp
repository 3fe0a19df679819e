#include "path/easing.h"

#include <algorithm>
#include <cmath>

namespace flypath {

KeyEasing::KeyEasing(const CameraPath& path) {
    times_.reserve(path.keys.size());
    for (const Keyframe& k : path.keys)
        times_.push_back(k.time);
    for (std::size_t i = 0; i + 1 < path.keys.size(); ++i) {
        EaseCubic h;
        h.a = 1.0 - path.keys[i].ease.out;
        h.b = 1.0 - path.keys[i + 1].ease.in;
        any_ = any_ || !h.identity();
        segments_.push_back(h);
    }
}

std::size_t KeyEasing::segmentAt(double t, OrientationTrack::Side side) const {
    // As OrientationTrack::segmentAt: a time on a key belongs to the segment starting
    // there, or with Side::Before to the one ending there.
    const auto it = side == OrientationTrack::Side::Before
                        ? std::lower_bound(times_.begin(), times_.end(), t)
                        : std::upper_bound(times_.begin(), times_.end(), t);
    const std::size_t after = static_cast<std::size_t>(it - times_.begin());
    return std::min(after == 0 ? 0 : after - 1, segments_.size() - 1);
}

double KeyEasing::warp(double t) const {
    if (!any_ || segments_.empty())
        return t;
    t = std::clamp(t, times_.front(), times_.back());
    const std::size_t i = segmentAt(t, OrientationTrack::Side::Central);
    if (segments_[i].identity())
        return t;
    const double span = times_[i + 1] - times_[i];
    const double u = std::clamp((t - times_[i]) / span, 0.0, 1.0);
    return times_[i] + segments_[i].value(u) * span;
}

double KeyEasing::rate(double t, OrientationTrack::Side side) const {
    if (!any_ || segments_.empty())
        return 1.0;
    t = std::clamp(t, times_.front(), times_.back());
    const std::size_t i = segmentAt(t, side);
    const double u = std::clamp((t - times_[i]) / (times_[i + 1] - times_[i]), 0.0, 1.0);
    return segments_[i].slope(u);
}

double KeyEasing::rateChange(double t, OrientationTrack::Side side) const {
    if (!any_ || segments_.empty())
        return 0.0;
    t = std::clamp(t, times_.front(), times_.back());
    const std::size_t i = segmentAt(t, side);
    const double span = times_[i + 1] - times_[i];
    const double u = std::clamp((t - times_[i]) / span, 0.0, 1.0);
    return segments_[i].curvature(u) / span;
}

bool hasEasing(const CameraPath& path) {
    return std::any_of(path.keys.begin(), path.keys.end(),
                       [](const Keyframe& k) { return k.ease.in != 0.0 || k.ease.out != 0.0; });
}

}  // namespace flypath
