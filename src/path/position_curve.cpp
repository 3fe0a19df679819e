#include "path/position_curve.h"

#include <algorithm>
#include <cmath>

namespace flypath {

template <class T>
std::size_t HermiteCurve<T>::segmentAt(double u) const {
    if (knots_.size() < 2)
        return 0;
    const auto it = std::upper_bound(knots_.begin(), knots_.end(), u);
    const std::size_t i =
        it == knots_.begin() ? 0 : static_cast<std::size_t>(it - knots_.begin()) - 1;
    return std::min(i, knots_.size() - 2);
}

template <class T>
T HermiteCurve<T>::value(double u) const {
    if (knots_.size() == 1)
        return values_.front();
    u = std::clamp(u, knots_.front(), knots_.back());
    const std::size_t i = segmentAt(u);
    const double h = knots_[i + 1] - knots_[i];
    const double s = (u - knots_[i]) / h;
    const double s2 = s * s;
    const double s3 = s2 * s;
    // h00 = 1 - h01, written so that a constant channel stays exactly constant.
    return values_[i] + (-2 * s3 + 3 * s2) * (values_[i + 1] - values_[i]) +
           (s3 - 2 * s2 + s) * h * out_[i] + (s3 - s2) * h * in_[i];
}

template <class T>
T HermiteCurve<T>::derivative(double u) const {
    if (knots_.size() == 1)
        return T(0.0);
    u = std::clamp(u, knots_.front(), knots_.back());
    const std::size_t i = segmentAt(u);
    const double h = knots_[i + 1] - knots_[i];
    const double s = (u - knots_[i]) / h;
    const double s2 = s * s;
    return ((-6 * s2 + 6 * s) * (values_[i + 1] - values_[i]) + (3 * s2 - 4 * s + 1) * h * out_[i] +
            (3 * s2 - 2 * s) * h * in_[i]) /
           h;
}

template class HermiteCurve<double>;
template class HermiteCurve<Vec3>;

namespace {

enum class TangentRule { Secant, CatmullRom, BarryGoldman };

template <class T>
HermiteCurve<T> makeCurve(const std::vector<double>& knots, const std::vector<T>& values,
                          TangentRule rule) {
    const std::size_t n = values.size();
    std::vector<T> secants;
    for (std::size_t i = 0; i + 1 < n; ++i) {
        secants.push_back((values[i + 1] - values[i]) / (knots[i + 1] - knots[i]));
    }
    std::vector<T> out;
    std::vector<T> in;
    if (rule == TangentRule::Secant) {
        out = secants;
        in = secants;
    } else {
        std::vector<T> m(n);
        m.front() = secants.front();
        m.back() = secants.back();
        for (std::size_t i = 1; i + 1 < n; ++i) {
            const T chord = (values[i + 1] - values[i - 1]) / (knots[i + 1] - knots[i - 1]);
            m[i] = rule == TangentRule::CatmullRom ? chord : secants[i - 1] + secants[i] - chord;
        }
        out.assign(m.begin(), m.end() - 1);
        in.assign(m.begin() + 1, m.end());
    }
    return HermiteCurve<T>(knots, values, std::move(out), std::move(in));
}

/// Fritsch-Carlson monotone cubic through (times, params), both increasing.
HermiteCurve<double> monotoneMap(const std::vector<double>& times,
                                 const std::vector<double>& params) {
    const std::size_t n = times.size();
    std::vector<double> h;
    std::vector<double> delta;
    for (std::size_t i = 0; i + 1 < n; ++i) {
        h.push_back(times[i + 1] - times[i]);
        delta.push_back((params[i + 1] - params[i]) / h.back());
    }
    std::vector<double> m(n);
    m.front() = delta.front();
    m.back() = delta.back();
    for (std::size_t i = 1; i + 1 < n; ++i) {
        // Weighted harmonic mean (Fritsch-Butland, as scipy's PCHIP): never more
        // than 3 times either secant, which keeps the cubic monotone.
        const double w1 = 2 * h[i] + h[i - 1];
        const double w2 = h[i] + 2 * h[i - 1];
        m[i] = (w1 + w2) / (w1 / delta[i - 1] + w2 / delta[i]);
    }
    std::vector<double> out(m.begin(), m.end() - 1);
    std::vector<double> in(m.begin() + 1, m.end());
    return HermiteCurve<double>(times, params, std::move(out), std::move(in));
}

}  // namespace

PathCurves::PathCurves(const CameraPath& path) : mode_(path.position) {
    std::vector<Vec3> positions;
    std::vector<double> fovs;
    std::vector<Vec3> targets;
    std::vector<Vec3> ups;
    hasTargets_ = allKeysHaveLookAt(path);
    for (const Keyframe& k : path.keys) {
        times_.push_back(k.time);
        positions.push_back(k.position);
        fovs.push_back(k.fov);
        if (hasTargets_) {
            targets.push_back(*k.lookAt);
            ups.push_back(k.up);
        }
    }
    std::vector<double> knots = times_;
    TangentRule positionRule = TangentRule::CatmullRom;
    TangentRule channelRule = TangentRule::CatmullRom;
    if (mode_ == PositionMode::Linear) {
        positionRule = channelRule = TangentRule::Secant;
    } else if (mode_ == PositionMode::Centripetal) {
        positionRule = TangentRule::BarryGoldman;
        std::vector<double> spacing;
        double largest = 0.0;
        for (std::size_t i = 0; i + 1 < positions.size(); ++i) {
            spacing.push_back(std::sqrt(glm::length(positions[i + 1] - positions[i])));
            largest = std::max(largest, spacing.back());
        }
        // A segment where the camera stays put would get a zero knot interval;
        // give it a small one instead (it then stays nearly still in space
        // while the time map spends the segment's duration on it).
        for (std::size_t i = 0; i < spacing.size(); ++i) {
            spacing[i] =
                largest > 0.0 ? std::max(spacing[i], 1e-3 * largest) : times_[i + 1] - times_[i];
        }
        knots.assign(1, 0.0);
        for (double s : spacing)
            knots.push_back(knots.back() + s);
        timeToParameter_ = monotoneMap(times_, knots);
    }
    position_ = makeCurve(knots, positions, positionRule);
    fov_ = makeCurve(knots, fovs, channelRule);
    if (hasTargets_) {
        target_ = makeCurve(knots, targets, channelRule);
        up_ = makeCurve(knots, ups, channelRule);
    }
}

double PathCurves::parameter(double t, double* rate) const {
    if (mode_ != PositionMode::Centripetal) {
        if (rate)
            *rate = 1.0;
        return t;
    }
    if (rate)
        *rate = timeToParameter_.derivative(t);
    return timeToParameter_.value(t);
}

Vec3 PathCurves::position(double t) const {
    return position_.value(parameter(t, nullptr));
}

Vec3 PathCurves::velocity(double t) const {
    double rate = 1.0;
    const double u = parameter(t, &rate);
    if (t < times_.front() || t > times_.back())
        return Vec3(0.0);
    return position_.derivative(u) * rate;
}

double PathCurves::fov(double t) const {
    return fov_.value(parameter(t, nullptr));
}

Vec3 PathCurves::target(double t) const {
    return target_.value(parameter(t, nullptr));
}

Vec3 PathCurves::up(double t) const {
    return up_.value(parameter(t, nullptr));
}

}  // namespace flypath
