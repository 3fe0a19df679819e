#include "path/arc_length.h"

#include <algorithm>
#include <cmath>

namespace flypath {

namespace {
// Gauss-Legendre, 5 points on [-1, 1].
constexpr double kNodes[5] = {-0.9061798459386640, -0.5384693101056831, 0.0, 0.5384693101056831,
                              0.9061798459386640};
constexpr double kWeights[5] = {0.2369268850561891, 0.4786286704993665, 0.5688888888888889,
                                0.4786286704993665, 0.2369268850561891};
}  // namespace

ArcLengthTable::ArcLengthTable(const PathCurves& curves, int subdivisions)
    : curves_(&curves), subdivisions_(subdivisions) {
    const std::vector<double>& keys = curves.times();
    times_.push_back(keys.front());
    lengths_.push_back(0.0);
    for (std::size_t i = 0; i + 1 < keys.size(); ++i) {
        for (int j = 1; j <= subdivisions; ++j) {
            const double t = j == subdivisions
                                 ? keys[i + 1]
                                 : keys[i] + (keys[i + 1] - keys[i]) * j / subdivisions;
            lengths_.push_back(lengths_.back() + integrate(times_.back(), t));
            times_.push_back(t);
        }
    }
}

double ArcLengthTable::integrate(double a, double b) const {
    const double half = 0.5 * (b - a);
    const double mid = 0.5 * (a + b);
    double sum = 0.0;
    for (int k = 0; k < 5; ++k)
        sum += kWeights[k] * glm::length(curves_->velocity(mid + half * kNodes[k]));
    return sum * half;
}

double ArcLengthTable::lengthAt(double t) const {
    t = std::clamp(t, times_.front(), times_.back());
    const auto it = std::upper_bound(times_.begin(), times_.end(), t);
    std::size_t k = it == times_.begin() ? 0 : static_cast<std::size_t>(it - times_.begin()) - 1;
    k = std::min(k, times_.size() - 2);
    return lengths_[k] + integrate(times_[k], t);
}

double ArcLengthTable::timeAtLength(double s) const {
    if (s <= 0.0)
        return times_.front();
    if (s >= lengths_.back())
        return times_.back();
    const auto it = std::upper_bound(lengths_.begin(), lengths_.end(), s);
    std::size_t k = static_cast<std::size_t>(it - lengths_.begin()) - 1;
    k = std::min(k, times_.size() - 2);
    double lo = times_[k];
    double hi = times_[k + 1];
    const double pieceLength = lengths_[k + 1] - lengths_[k];
    if (pieceLength <= 0.0)
        return lo;
    // Start from linear interpolation in the piece, then Newton on
    // f(t) = s(t) - s with bisection whenever a step leaves the bracket.
    double t = lo + (hi - lo) * (s - lengths_[k]) / pieceLength;
    for (int iteration = 0; iteration < 50; ++iteration) {
        const double f = lengths_[k] + integrate(times_[k], t) - s;
        if (std::fabs(f) <= 1e-13 * lengths_.back())
            break;
        if (f > 0.0) {
            hi = t;
        } else {
            lo = t;
        }
        const double speed = glm::length(curves_->velocity(t));
        double next = speed > 0.0 ? t - f / speed : 0.5 * (lo + hi);
        if (!(next > lo && next < hi))
            next = 0.5 * (lo + hi);
        if (hi - lo <= 1e-15 * std::max(1.0, std::fabs(t)))
            break;
        t = next;
    }
    return t;
}

double ArcLengthTable::segmentLength(std::size_t i) const {
    const std::size_t begin = i * static_cast<std::size_t>(subdivisions_);
    return lengths_[begin + static_cast<std::size_t>(subdivisions_)] - lengths_[begin];
}

}  // namespace flypath
