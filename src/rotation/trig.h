#pragma once
/// acos for the outer arc of a SQUAD sample, inlined.
///
/// A SQUAD sample is three slerps along arcs whose angles lie in [0, pi]. The
/// two inner arcs' angles are precomputed; the outer one's comes from a dot
/// product every sample, and glibc's acos (correctly rounded) was a third of
/// a sample's cost: 20 ns of 70. This polynomial kernel is within 1e-15 of it
/// (tests/trig_test.cpp) and brought a sample to 55 ns (docs/benchmarks.md).
/// sin and cos stay libm's: glibc picks FMA versions at run time, which were
/// faster here than the same kind of polynomial compiled for baseline x86-64
/// (81 ns a sample with them).

#include <cmath>

namespace flypath {

/// acos c for c in [-1, 1], from asin on [0, 1/2]:
///   |c| <= 1/2:  acos c = pi/2 - asin c
///   c > 1/2:     acos c = 2 asin y,       y = sqrt((1 - c) / 2) <= 1/2
///   c < -1/2:    acos c = pi - 2 asin y,  y = sqrt((1 + c) / 2)
/// with asin y = y + y t P(t), t = y^2, and P a degree-11 Chebyshev fit of
/// (asin sqrt(t) - sqrt(t)) / t^(3/2) on [0, 1/4] (mpmath.chebyfit, error
/// 2.3e-16 in P, below 3e-17 in acos; fit_asin_kernel.py beside this file
/// derives the coefficients). Outside [-1, 1] (and NaN) it is libm's.
inline double arcCos(double c) {
    if (!(std::abs(c) <= 1.0))
        return std::acos(c);
    auto asinSmall = [](double y, double t) {  // asin y for 0 <= |y| <= 1/2, t = y^2
        // P(t) = p0 + p1 t + ... + p11 t^11 by Estrin's scheme: independent pairs
        // combined with t^2, t^4, t^8, a shorter dependency chain than Horner's.
        const double t2 = t * t;
        const double t4 = t2 * t2;
        const double t8 = t4 * t4;
        const double p = (0.1666666666666665 + 0.07500000000020764 * t) +
                         t2 * (0.044642857103423646 + 0.03038194736709848 * t) +
                         t4 * ((0.02237204763174451 + 0.017355259955786323 * t) +
                               t2 * (0.013929652902326633 + 0.011875494382636922 * t)) +
                         t8 * ((0.0078029494773533175 + 0.01603551434914882 * t) +
                               t2 * (-0.010749050339697808 + 0.028169218060881414 * t));
        return y + y * t * p;
    };
    constexpr double kHalfPiHead = 1.5707963267948966;  // pi/2 rounded
    constexpr double kHalfPiTail = 6.123233995736766e-17;
    if (std::abs(c) <= 0.5)
        return kHalfPiHead - (asinSmall(c, c * c) - kHalfPiTail);
    const double t = (1.0 - std::abs(c)) * 0.5;  // exact for |c| >= 1/2
    const double twiceAsin = 2.0 * asinSmall(std::sqrt(t), t);
    if (c > 0.0)
        return twiceAsin;
    return 2.0 * kHalfPiHead - (twiceAsin - 2.0 * kHalfPiTail);
}

}  // namespace flypath
