#include "rotation/rotation_spline.h"

#include <array>
#include <cmath>

#include "rotation/segment_tracks.h"

namespace flypath {
namespace {

Mat3 skew(const Vec3& x) {
    Mat3 m(0.0);  // glm: m[column][row]
    m[1][0] = -x.z;
    m[2][0] = x.y;
    m[0][1] = x.z;
    m[2][1] = -x.x;
    m[0][2] = -x.y;
    m[1][2] = x.x;
    return m;
}

/// scipy's _angular_rate_to_rotvec_dot_matrix: d r / dt = A(r) omega.
Mat3 rateToRotvecDot(const Vec3& r) {
    const double n = glm::length(r);
    const double k =
        n > 1e-4 ? (1.0 - 0.5 * n / std::tan(0.5 * n)) / (n * n) : 1.0 / 12.0 + n * n / 720.0;
    const Mat3 s = skew(r);
    return Mat3(1.0) + 0.5 * s + k * (s * s);
}

/// scipy's _rotvec_dot_to_angular_rate_matrix: omega = A(r)^-1 d r / dt.
Mat3 rotvecDotToRate(const Vec3& r) {
    const double n = glm::length(r);
    const double k1 = n > 1e-4 ? (1.0 - std::cos(n)) / (n * n) : 0.5 - n * n / 24.0;
    const double k2 = n > 1e-4 ? (n - std::sin(n)) / (n * n * n) : 1.0 / 6.0 - n * n / 120.0;
    const Mat3 s = skew(r);
    return Mat3(1.0) - k1 * s + k2 * (s * s);
}

/// scipy's _angular_acceleration_nonlinear_term.
Vec3 nonlinearTerm(const Vec3& r, const Vec3& rDot) {
    const double n = glm::length(r);
    const double dp = glm::dot(r, rDot);
    const Vec3 cp = glm::cross(r, rDot);
    const Vec3 ccp = glm::cross(r, cp);
    const Vec3 dccp = glm::cross(rDot, cp);
    double k1, k2, k3;
    if (n > 1e-4) {
        const double n2 = n * n;
        k1 = (-n * std::sin(n) - 2.0 * (std::cos(n) - 1.0)) / (n2 * n2);
        k2 = (-2.0 * n + 3.0 * std::sin(n) - n * std::cos(n)) / (n2 * n2 * n);
        k3 = (n - std::sin(n)) / (n2 * n);
    } else {
        k1 = 1.0 / 12.0 - n * n / 180.0;
        k2 = -1.0 / 60.0 + n * n / 12604.0;  // scipy's constant, as written
        k3 = 1.0 / 6.0 - n * n / 120.0;
    }
    return dp * (k1 * cp + k2 * ccp) + k3 * dccp;
}

/// A block-tridiagonal system with 3x3 blocks, L_j x_{j-1} + d_j x_j + U_j x_{j+1} = b_j,
/// factored once by block elimination (no pivoting: the spline's blocks are diagonally
/// dominant) and solved for any right-hand side.
class BlockTridiagonal {
  public:
    BlockTridiagonal(std::vector<Mat3> lower, const std::vector<double>& diagonal,
                     const std::vector<Mat3>& upper)
        : lower_(std::move(lower)), c_(diagonal.size()), pivotInverse_(diagonal.size()) {
        for (std::size_t j = 0; j < diagonal.size(); ++j) {
            const Mat3 pivot =
                j == 0 ? Mat3(diagonal[j]) : Mat3(diagonal[j]) - lower_[j] * c_[j - 1];
            pivotInverse_[j] = glm::inverse(pivot);
            c_[j] = pivotInverse_[j] * upper[j];
        }
    }

    std::vector<Vec3> solve(const std::vector<Vec3>& b) const {
        const std::size_t m = b.size();
        std::vector<Vec3> y(m), x(m);
        for (std::size_t j = 0; j < m; ++j)
            y[j] = pivotInverse_[j] * (j == 0 ? b[j] : b[j] - lower_[j] * y[j - 1]);
        for (std::size_t j = m; j-- > 0;)
            x[j] = j + 1 == m ? y[j] : y[j] - c_[j] * x[j + 1];
        return x;
    }

  private:
    std::vector<Mat3> lower_, c_, pivotInverse_;
};

/// The spline's system, one row per unknown key rate x_j: a linear part, and on the right
/// b0_j minus scipy's nonlinear term of the segment arriving at that key, evaluated at x_j
/// (through that segment's A(r)).
struct RateRows {
    std::vector<Vec3> b0;
    std::vector<Vec3> arrivingRotvec;
    std::vector<Mat3> arrivingA;
};

/// scipy's iteration for the rates (RotationSpline._solve_for_angular_rates, MAX_ITER and
/// TOL): solve the linear part with the nonlinear term of the current rates on the right,
/// until no rate moves by 1e-9 (relative, 1 + |rate|) or 10 steps have run. The 10 steps
/// are part of scipy's definition of the curve: where the iteration has not settled by
/// then, scipy returns its tenth iterate, and so does this. `rates` holds the initial guess
/// on entry. The open and the closed spline differ only in `solveLinear`.
template <class SolveLinear>
void iterateRates(const RateRows& rows, std::vector<Vec3>& rates, const SolveLinear& solveLinear) {
    constexpr int kMaxIterations = 10;
    constexpr double kTolerance = 1e-9;
    const std::size_t m = rates.size();
    std::vector<Vec3> b(m);
    for (int iteration = 0; iteration < kMaxIterations; ++iteration) {
        for (std::size_t j = 0; j < m; ++j)
            b[j] = rows.b0[j] - nonlinearTerm(rows.arrivingRotvec[j], rows.arrivingA[j] * rates[j]);
        const std::vector<Vec3> solution = solveLinear(b);
        bool converged = true;
        for (std::size_t j = 0; j < m; ++j) {
            for (int e = 0; e < 3; ++e) {
                const double step = std::abs(solution[j][e] - rates[j][e]);
                converged = converged && step < kTolerance * (1.0 + std::abs(solution[j][e]));
            }
        }
        rates = solution;
        if (converged)
            break;
    }
}

/// What the solvers share: the segments' durations and rotation vectors, and scipy's
/// A(r) and A(r)^-1 per segment.
struct Segments {
    const std::vector<double>& dt;
    const std::vector<Vec3>& rotvecs;
    std::vector<Mat3> a, aInv;

    Segments(const std::vector<double>& durations, const std::vector<Vec3>& rotationVectors)
        : dt(durations), rotvecs(rotationVectors) {
        for (const Vec3& r : rotvecs) {
            a.push_back(rateToRotvecDot(r));
            aInv.push_back(rotvecDotToRate(r));
        }
    }

    /// The key between segments p and k: L w_p-side + D w + U w_k-side = b0 (scipy's rows).
    Mat3 lower(std::size_t p) const { return 2.0 * aInv[p] / dt[p]; }
    Mat3 upper(std::size_t k) const { return 2.0 * a[k] / dt[k]; }
    double diagonal(std::size_t p, std::size_t k) const {
        return 4.0 * (1.0 / dt[p] + 1.0 / dt[k]);
    }
    Vec3 b0(std::size_t p, std::size_t k) const {
        return 6.0 * (rotvecs[p] / (dt[p] * dt[p]) + rotvecs[k] / (dt[k] * dt[k]));
    }
};

/// scipy's _solve_for_angular_rates. On entry rates[k] = rotvecs[k] / dt[k]; on exit
/// rates[k] is the body rate at key k (the start of segment k) and rotvecsDot[k] the
/// derivative of r_k at the end of segment k. Row j of the system (unknown: the rate at
/// interior key j + 1) is L_j w_j + D_j w_{j+1} + U_j w_{j+2} = b_j; solved by block
/// elimination (the blocks are diagonally dominant: D = 4 (1/dt_j + 1/dt_{j+1}) I). The end
/// rates stay the first and last segments' mean rates.
void solveOpenRates(const Segments& s, std::vector<Vec3>& rates, std::vector<Vec3>& rotvecsDot) {
    const std::size_t segments = s.dt.size();
    const std::size_t m = segments - 1;  // interior keys
    const Vec3 first = rates.front();
    const Vec3 last = rates.back();
    std::vector<Mat3> lower(m), upper(m);
    std::vector<double> diagonal(m);
    RateRows rows;
    for (std::size_t j = 0; j < m; ++j) {
        lower[j] = s.lower(j);
        upper[j] = s.upper(j + 1);
        diagonal[j] = s.diagonal(j, j + 1);
        rows.b0.push_back(s.b0(j, j + 1));
        rows.arrivingRotvec.push_back(s.rotvecs[j]);
        rows.arrivingA.push_back(s.a[j]);
    }
    rows.b0.front() -= lower.front() * first;
    rows.b0.back() -= upper.back() * last;
    const BlockTridiagonal system(lower, diagonal, upper);
    // The rate at key j + 1, as scipy holds it during the iteration.
    std::vector<Vec3> interior(rates.begin(), rates.end() - 1);
    iterateRates(rows, interior, [&](const std::vector<Vec3>& b) { return system.solve(b); });
    for (std::size_t k = 0; k < segments; ++k)
        rotvecsDot[k] = s.a[k] * (k < m ? interior[k] : last);
    rates.front() = first;
    for (std::size_t k = 1; k < segments; ++k)
        rates[k] = interior[k - 1];
}

/// A closed spline: the interior equations at every key, the seam included (key
/// segments ≡ key 0), so the system is block-cyclic. x_0 is split off: the other rows
/// are block-tridiagonal in x_1 .. x_{m-1} with x_0 on the right (x_k = P_k - Q_k x_0),
/// and row 0 then gives x_0. Same iteration as the open spline, from the mean rate of the
/// segment arriving at each key.
void solvePeriodicRates(const Segments& s, std::vector<Vec3>& rates,
                        std::vector<Vec3>& rotvecsDot) {
    const std::size_t m = s.dt.size();  // unknowns: the rates at keys 0 .. m-1
    std::vector<Mat3> lower(m), upper(m);
    std::vector<double> diagonal(m);
    std::vector<Vec3> omega(m);
    RateRows rows;
    for (std::size_t k = 0; k < m; ++k) {
        const std::size_t p = (k + m - 1) % m;  // the segment arriving at key k
        lower[k] = s.lower(p);
        upper[k] = s.upper(k);
        diagonal[k] = s.diagonal(p, k);
        rows.b0.push_back(s.b0(p, k));
        rows.arrivingRotvec.push_back(s.rotvecs[p]);
        rows.arrivingA.push_back(s.a[p]);
        omega[k] = s.rotvecs[p] / s.dt[p];
    }
    const BlockTridiagonal inner(std::vector<Mat3>(lower.begin() + 1, lower.end()),
                                 std::vector<double>(diagonal.begin() + 1, diagonal.end()),
                                 std::vector<Mat3>(upper.begin() + 1, upper.end()));
    // T Q = E, column by column: E's blocks are L_1 (row 1) and U_{m-1} (row m-1).
    std::array<std::vector<Vec3>, 3> q;
    for (int column = 0; column < 3; ++column) {
        std::vector<Vec3> e(m - 1, Vec3(0.0));
        e.front() += lower[1][column];
        e.back() += upper[m - 1][column];
        q[static_cast<std::size_t>(column)] = inner.solve(e);
    }
    const auto qBlock = [&](std::size_t k) {  // Q_k, k in 1 .. m-1
        return Mat3(q[0][k - 1], q[1][k - 1], q[2][k - 1]);
    };
    const Mat3 schur = Mat3(diagonal[0]) - lower[0] * qBlock(m - 1) - upper[0] * qBlock(1);
    const Mat3 schurInverse = glm::inverse(schur);
    std::vector<Vec3> bInner(m - 1), solution(m);
    const auto solveCyclic = [&](const std::vector<Vec3>& b) {
        std::copy(b.begin() + 1, b.end(), bInner.begin());
        const std::vector<Vec3> particular = inner.solve(bInner);
        solution[0] =
            schurInverse * (b[0] - lower[0] * particular[m - 2] - upper[0] * particular[0]);
        for (std::size_t k = 1; k < m; ++k)
            solution[k] = particular[k - 1] - qBlock(k) * solution[0];
        return solution;
    };
    iterateRates(rows, omega, solveCyclic);
    for (std::size_t k = 0; k < m; ++k) {
        rates[k] = omega[k];
        rotvecsDot[k] = s.a[k] * omega[(k + 1) % m];
    }
}

/// scipy's RotationSpline (scipy/spatial/transform/_rotation_spline.py, 1.10), rewritten:
/// on segment k the rotation is q_k exp(r_k(tau)), r_k a cubic in tau = t - t_k in q_k's
/// own axes with r_k(0) = 0, r_k(dt_k) = the rotation vector of q_k^-1 q_{k+1}. The body
/// angular rates at the interior keys make the angular acceleration continuous; they solve
/// a block-tridiagonal system that depends on them through a quadratic term, iterated
/// (at most 10 times, to 1e-9) as scipy does. The end rates are fixed at the first and
/// last segments' mean rates (scipy's end conditions), so the curve is the same one.
class SplineTrack final : public SegmentTrack<SplineTrack> {
  public:
    SplineTrack(std::vector<double> times, const std::vector<Quat>& keys, bool periodic)
        : SegmentTrack(std::move(times)), keys_(keys) {
        const std::size_t segments = keys.size() - 1;
        std::vector<double> dt(segments);
        std::vector<Vec3> rotvecs(segments), rates(segments), rotvecsDot(segments);
        for (std::size_t k = 0; k < segments; ++k) {
            dt[k] = times_[k + 1] - times_[k];
            rotvecs[k] = rotationVector(conjugate(keys[k]) * keys[k + 1]);
            rates[k] = rotvecs[k] / dt[k];
        }
        rotvecsDot = rates;
        for (std::size_t k = 0; k < segments; ++k)
            fastestMeanRate_ = std::max(fastestMeanRate_, glm::length(rates[k]));
        if (periodic)
            solvePeriodicRates(Segments(dt, rotvecs), rates, rotvecsDot);
        else if (segments >= 2)
            solveOpenRates(Segments(dt, rotvecs), rates, rotvecsDot);
        for (std::size_t k = 0; k < segments; ++k) {
            const double d = dt[k];
            cubic_.push_back((-2.0 * rotvecs[k] + d * rates[k] + d * rotvecsDot[k]) / (d * d * d));
            quadratic_.push_back((3.0 * rotvecs[k] - 2.0 * d * rates[k] - d * rotvecsDot[k]) /
                                 (d * d));
            linear_.push_back(rates[k]);
        }
        durations_ = std::move(dt);
    }

    Quat evaluate(std::size_t k, double h) const {
        const double tau = h * durations_[k];
        const Vec3 r = ((cubic_[k] * tau + quadratic_[k]) * tau + linear_[k]) * tau;
        return keys_[k] * exp(pure(0.5 * r));
    }

    /// False when the iteration for the angular rates ran away (see splineSolvable): a
    /// coefficient is not finite, or a key's rate is more than kSplineExplodingRateFactor
    /// times the fastest segment's mean rate. linear_ holds the rate at every key but the
    /// last, whose rate is the last segment's mean rate (open) or the first key's (closed).
    bool solved() const {
        for (const std::vector<Vec3>* coefficients : {&cubic_, &quadratic_, &linear_}) {
            for (const Vec3& c : *coefficients) {
                if (!(std::isfinite(c.x) && std::isfinite(c.y) && std::isfinite(c.z)))
                    return false;
            }
        }
        double peak = 0.0;
        for (const Vec3& rate : linear_)
            peak = std::max(peak, glm::length(rate));
        return peak <= kSplineExplodingRateFactor * fastestMeanRate_;
    }

  private:
    std::vector<Quat> keys_;
    std::vector<double> durations_;
    std::vector<Vec3> cubic_, quadratic_, linear_;
    double fastestMeanRate_ = 0.0;  ///< the largest |rotvec_k| / dt_k
};

}  // namespace

std::unique_ptr<OrientationTrack> makeSplineTrack(const OrientationKeys& keys, TrackEnds ends) {
    validateKeys(keys.times, keys.rotations.size());
    return std::make_unique<SplineTrack>(keys.times, alignedKeys(keys.rotations),
                                         ends == TrackEnds::Closed && keys.times.size() >= 3);
}

bool splineSolvable(const OrientationKeys& keys, TrackEnds ends) {
    validateKeys(keys.times, keys.rotations.size());
    return SplineTrack(keys.times, alignedKeys(keys.rotations),
                       ends == TrackEnds::Closed && keys.times.size() >= 3)
        .solved();
}

}  // namespace flypath
