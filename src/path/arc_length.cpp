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

ArcLengthTable::ArcLengthTable(const PathCurves& curves, int subdivisions, Detail detail)
    : curves_(&curves), subdivisions_(subdivisions), detail_(detail) {
    const std::size_t segments = curves.times().size() - 1;
    const auto perSegment = static_cast<std::size_t>(subdivisions);
    lengths_.reserve((detail == Detail::Pieces ? segments * perSegment : segments) + 1);
    lengths_.push_back(0.0);
    double length = 0.0;
    for (std::size_t k = 0; k < segments * perSegment; ++k) {
        length += integrate(boundaryTime(k), boundaryTime(k + 1), k / perSegment);
        if (detail == Detail::Pieces || (k + 1) % perSegment == 0)
            lengths_.push_back(length);
    }
}

double ArcLengthTable::boundaryTime(std::size_t k) const {
    const std::vector<double>& keys = curves_->times();
    const std::size_t i = k / static_cast<std::size_t>(subdivisions_);
    const int j = static_cast<int>(k % static_cast<std::size_t>(subdivisions_));
    if (j == 0)
        return keys[i];
    return keys[i] + (keys[i + 1] - keys[i]) * j / subdivisions_;
}

std::size_t ArcLengthTable::segmentOf(std::size_t piece) const {
    return piece / static_cast<std::size_t>(subdivisions_);
}

std::size_t ArcLengthTable::pieceAt(double t) const {
    // upper_bound over the boundaries, less one.
    std::size_t lo = 0;
    std::size_t hi = lengths_.size();
    while (lo < hi) {
        const std::size_t mid = lo + (hi - lo) / 2;
        if (boundaryTime(mid) <= t) {
            lo = mid + 1;
        } else {
            hi = mid;
        }
    }
    const std::size_t k = lo == 0 ? 0 : lo - 1;
    return std::min(k, lengths_.size() - 2);
}

double ArcLengthTable::integrate(double a, double b, std::size_t segment) const {
    const double half = 0.5 * (b - a);
    const double mid = 0.5 * (a + b);
    double sum = 0.0;
    for (int k = 0; k < 5; ++k)
        sum += kWeights[k] * glm::length(curves_->velocity(mid + half * kNodes[k], segment));
    return sum * half;
}

double ArcLengthTable::lengthAt(double t) const {
    t = std::clamp(t, curves_->times().front(), curves_->times().back());
    const std::size_t k = pieceAt(t);
    return lengths_[k] + integrate(boundaryTime(k), t, segmentOf(k));
}

double ArcLengthTable::timeAtLength(double s) const {
    if (s <= 0.0)
        return curves_->times().front();
    if (s >= lengths_.back())
        return curves_->times().back();
    const auto it = std::upper_bound(lengths_.begin(), lengths_.end(), s);
    std::size_t k = static_cast<std::size_t>(it - lengths_.begin()) - 1;
    k = std::min(k, lengths_.size() - 2);
    const double pieceStart = boundaryTime(k);
    double lo = pieceStart;
    double hi = boundaryTime(k + 1);
    const double pieceLength = lengths_[k + 1] - lengths_[k];
    if (pieceLength <= 0.0)
        return lo;
    // Start from linear interpolation in the piece, then Newton on
    // f(t) = s(t) - s with bisection whenever a step leaves the bracket.
    double t = lo + (hi - lo) * (s - lengths_[k]) / pieceLength;
    for (int iteration = 0; iteration < 50; ++iteration) {
        const double f = lengths_[k] + integrate(pieceStart, t, segmentOf(k)) - s;
        if (std::fabs(f) <= 1e-13 * lengths_.back())
            break;
        if (f > 0.0) {
            hi = t;
        } else {
            lo = t;
        }
        const double speed = glm::length(curves_->velocity(t, segmentOf(k)));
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
    const std::size_t step =
        detail_ == Detail::Pieces ? static_cast<std::size_t>(subdivisions_) : 1;
    return lengths_[(i + 1) * step] - lengths_[i * step];
}

}  // namespace flypath
