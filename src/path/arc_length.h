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
    /// What the table keeps: the length at every piece boundary (for lengthAt and
    /// timeAtLength, 0.5 KB a segment at 64 pieces), or at the keys only (for
    /// totalLength and segmentLength, the same numbers bit for bit).
    enum class Detail { Pieces, Keys };

    ArcLengthTable(const PathCurves& curves, int subdivisions = 64, Detail detail = Detail::Pieces);

    double totalLength() const { return lengths_.back(); }
    /// Arc length from the first key to time t. Needs Detail::Pieces.
    double lengthAt(double t) const;
    /// The time at which the arc length from the first key is s (clamped).
    /// Needs Detail::Pieces.
    double timeAtLength(double s) const;
    /// Length of key segment i (between key i and key i + 1).
    double segmentLength(std::size_t i) const;

  private:
    /// The length from a to b, both in key segment `segment` (a hint: the
    /// result is the same for any).
    double integrate(double a, double b, std::size_t segment) const;
    /// The key segment of piece boundary or piece k (Detail::Pieces).
    std::size_t segmentOf(std::size_t piece) const;
    /// The time of piece boundary k (k / subdivisions_ keys in), computed
    /// again rather than stored: the table is 8 bytes a piece, not 16.
    double boundaryTime(std::size_t k) const;
    /// The piece that holds t: the last boundary at or before it (clamped).
    std::size_t pieceAt(double t) const;

    const PathCurves* curves_;
    int subdivisions_;
    Detail detail_;
    std::vector<double> lengths_;  ///< s at each piece boundary, or at each key
};

}  // namespace flypath
