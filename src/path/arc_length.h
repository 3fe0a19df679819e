#pragma once
/// Arc length along a path's position curve, and its inverse, for
/// `speed: constant`.

#include <cstddef>
#include <vector>

#include "path/position_curve.h"

namespace flypath {

/// Cumulative arc length s(t) of PathCurves::position over the key times,
/// integrated with 5-point Gauss-Legendre on `subdivisions` pieces per key
/// segment; inverted by safeguarded Newton steps. Far more accurate than the
/// 0.1% of the path length `speed: constant` promises (tested).
class ArcLengthTable {
  public:
    ArcLengthTable(const PathCurves& curves, int subdivisions = 64);

    double totalLength() const { return lengths_.back(); }
    /// Arc length from the first key to time t.
    double lengthAt(double t) const;
    /// The time at which the arc length from the first key is s (clamped).
    double timeAtLength(double s) const;
    /// Length of key segment i (between key i and key i + 1).
    double segmentLength(std::size_t i) const;

  private:
    double integrate(double a, double b) const;

    const PathCurves* curves_;
    int subdivisions_;
    std::vector<double> times_;    ///< piece boundaries
    std::vector<double> lengths_;  ///< s at each boundary
};

}  // namespace flypath
