#include "rotation/orientation_track.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>

#include "rotation/trig.h"

namespace flypath {

namespace {

Vec3 vectorPart(const Quat& q) {
    return Vec3(q.x, q.y, q.z);
}
Quat pure(const Vec3& v) {
    return Quat(0.0, v.x, v.y, v.z);
}

/// The rotation vector that takes `from` to `to` in world terms: 2 log(to from^-1).
Vec3 worldDelta(const Quat& from, const Quat& to) {
    Quat r = to * conjugate(from);
    if (r.w < 0.0)
        r = -r;
    return 2.0 * vectorPart(log(r));
}

/// Unit keys, hemisphere-aligned.
std::vector<Quat> alignedKeys(const std::vector<Quat>& rotations) {
    std::vector<Quat> aligned;
    aligned.reserve(rotations.size());
    for (const Quat& q : rotations)
        aligned.push_back(normalize(q));
    return alignHemispheres(std::move(aligned));
}

void validateKeys(const std::vector<double>& times, std::size_t count) {
    if (times.size() < 2)
        throw std::invalid_argument("an orientation track needs 2 or more keys");
    if (times.size() != count)
        throw std::invalid_argument("key times and values differ in count");
    for (std::size_t i = 1; i < times.size(); ++i) {
        if (!(times[i] > times[i - 1])) {
            throw std::invalid_argument("key times must be strictly increasing");
        }
    }
}

/// Piecewise tracks share the segment lookup; each segment maps (i, h) to a rotation.
/// Derived::evaluate is resolved statically (CRTP), so a sample costs one virtual call.
template <class Derived>
class SegmentTrack : public OrientationTrack {
  public:
    Quat at(double t) const final {
        const std::size_t i = segmentAt(t);
        const double h = std::clamp((t - times_[i]) * inverseDurations_[i], 0.0, 1.0);
        return static_cast<const Derived*>(this)->evaluate(i, h);
    }

  protected:
    explicit SegmentTrack(std::vector<double> times) : OrientationTrack(std::move(times)) {
        for (std::size_t i = 0; i + 1 < times_.size(); ++i) {
            inverseDurations_.push_back(1.0 / (times_[i + 1] - times_[i]));
        }
    }

  private:
    std::vector<double> inverseDurations_;
};

class SlerpTrack final : public SegmentTrack<SlerpTrack> {
  public:
    SlerpTrack(std::vector<double> times, std::vector<Quat> keys, bool normalizedLinear)
        : SegmentTrack(std::move(times)), keys_(std::move(keys)), nlerp_(normalizedLinear) {}

    Quat evaluate(std::size_t i, double h) const {
        return nlerp_ ? nlerp(keys_[i], keys_[i + 1], h) : slerp(keys_[i], keys_[i + 1], h);
    }

  private:
    std::vector<Quat> keys_;
    bool nlerp_;
};

Quat weighted(const Quat& a, double wa, const Quat& b, double wb) {
    return Quat(wa * a.w + wb * b.w, wa * a.x + wb * b.x, wa * a.y + wb * b.y, wa * a.z + wb * b.z);
}

/// A great-circle arc with its angle precomputed, so each evaluation costs one sincos:
/// sin((1-h) theta) = sin(theta) cos(h theta) - cos(theta) sin(h theta).
struct Arc {
    Quat from, to;
    double theta = 0.0;
    double cosTheta = 1.0;
    double inverseSin = 0.0;  ///< 0 marks an arc too short for the sin-ratio formula

    Arc() = default;
    Arc(const Quat& a, const Quat& b) : from(a), to(b) {
        theta = arcAngle(a, b);
        cosTheta = std::cos(theta);
        inverseSin = theta > 1e-6 ? 1.0 / std::sin(theta) : 0.0;
    }

    /// Same as slerpNoFlip(from, to, h), to rounding.
    Quat at(double h) const {
        if (inverseSin == 0.0)
            return slerpNoFlip(from, to, h);
        const double s = std::sin(h * theta), c = std::cos(h * theta);
        return weighted(from, c - cosTheta * s * inverseSin, to, s * inverseSin);
    }
};

/// slerpNoFlip(a, b, u) for the outer SQUAD blend, where a and b change every sample.
/// acos(dot) is accurate enough here: the weights depend on the angle only to second
/// order when the angle is small. Unit inputs give a unit result to rounding, so there is
/// no normalization.
Quat blend(const Quat& a, const Quat& b, double u) {
    const double c = std::clamp(dot(a, b), -1.0, 1.0);
    if (c > 1.0 - 1e-12 || c < -1.0 + 1e-12)
        return slerpNoFlip(a, b, u);
    const double theta = arcCos(c);  // rotation/trig.h
    const double inverseSin = 1.0 / std::sqrt(1.0 - c * c);
    const double s = std::sin(u * theta), co = std::cos(u * theta);
    return weighted(a, co - c * s * inverseSin, b, s * inverseSin);
}

/// SQUAD segments: key arc q_i -> q_{i+1} and control arc a_i -> b_i, blended with
/// weight 2h(1-h). The inner slerps follow their arcs as given (Shoemake): the keys
/// are hemisphere-aligned, and the flip decision must not change inside a segment.
class SquadTrack final : public SegmentTrack<SquadTrack> {
  public:
    SquadTrack(std::vector<double> times, const std::vector<Quat>& keys,
               const std::vector<Quat>& outgoing, const std::vector<Quat>& incoming)
        : SegmentTrack(std::move(times)) {
        keyArcs_.reserve(keys.size());
        controlArcs_.reserve(keys.size());
        for (std::size_t i = 0; i + 1 < keys.size(); ++i) {
            keyArcs_.emplace_back(keys[i], keys[i + 1]);
            controlArcs_.emplace_back(outgoing[i], incoming[i + 1]);
        }
    }

    Quat evaluate(std::size_t i, double h) const {
        return blend(keyArcs_[i].at(h), controlArcs_[i].at(h), 2.0 * h * (1.0 - h));
    }

  private:
    std::vector<Arc> keyArcs_;
    std::vector<Arc> controlArcs_;
};

class EulerTrack final : public SegmentTrack<EulerTrack> {
  public:
    explicit EulerTrack(const EulerKeys& keys)
        : SegmentTrack(keys.times), sequence_(keys.sequence), angles_(keys.angles) {}

    Quat evaluate(std::size_t i, double h) const {
        return quatFromEuler(sequence_, lerpEuler(angles_[i], angles_[i + 1], h));
    }

  private:
    EulerSequence sequence_;
    std::vector<EulerAngles> angles_;
};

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
        double lastChange = 0.0;  // of the rates in the iteration's last step, relative
        if (periodic)
            lastChange = solvePeriodic(dt, rotvecs, rates, rotvecsDot);
        else if (segments >= 2)
            lastChange = solveForAngularRates(dt, rotvecs, rates, rotvecsDot);
        settled_ = lastChange < kSettledChange;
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

    /// False when the iteration for the angular rates diverged (see splineSolvable):
    /// its last step still moved them (scipy's keys of p009: by a factor of 1e17 a
    /// step, to 1e170 rad/s), or they overflowed.
    bool settled() const {
        if (!settled_)
            return false;
        for (const std::vector<Vec3>* coefficients : {&cubic_, &quadratic_, &linear_}) {
            for (const Vec3& c : *coefficients) {
                if (!(std::isfinite(c.x) && std::isfinite(c.y) && std::isfinite(c.z)))
                    return false;
            }
        }
        return true;
    }

  private:
    static Mat3 skew(const Vec3& x) {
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
    static Mat3 rateToRotvecDot(const Vec3& r) {
        const double n = glm::length(r);
        const double k =
            n > 1e-4 ? (1.0 - 0.5 * n / std::tan(0.5 * n)) / (n * n) : 1.0 / 12.0 + n * n / 720.0;
        const Mat3 s = skew(r);
        return Mat3(1.0) + 0.5 * s + k * (s * s);
    }
    /// scipy's _rotvec_dot_to_angular_rate_matrix: omega = A(r)^-1 d r / dt.
    static Mat3 rotvecDotToRate(const Vec3& r) {
        const double n = glm::length(r);
        const double k1 = n > 1e-4 ? (1.0 - std::cos(n)) / (n * n) : 0.5 - n * n / 24.0;
        const double k2 = n > 1e-4 ? (n - std::sin(n)) / (n * n * n) : 1.0 / 6.0 - n * n / 120.0;
        const Mat3 s = skew(r);
        return Mat3(1.0) - k1 * s + k2 * (s * s);
    }
    /// scipy's _angular_acceleration_nonlinear_term.
    static Vec3 nonlinearTerm(const Vec3& r, const Vec3& rDot) {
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

    /// scipy's _solve_for_angular_rates. On entry rates[k] = rotvecs[k] / dt[k]; on exit
    /// rates[k] is the body rate at key k (the start of segment k) and rotvecsDot[k] the
    /// derivative of r_k at the end of segment k. Row j of the system (unknown: the rate at
    /// interior key j + 1) is L_j w_j + D_j w_{j+1} + U_j w_{j+2} = b_j; solved by block
    /// elimination (the blocks are diagonally dominant: D = 4 (1/dt_j + 1/dt_{j+1}) I).
    static double solveForAngularRates(const std::vector<double>& dt,
                                       const std::vector<Vec3>& rotvecs, std::vector<Vec3>& rates,
                                       std::vector<Vec3>& rotvecsDot) {
        const std::size_t segments = dt.size();
        const std::size_t m = segments - 1;  // interior keys
        std::vector<Mat3> a(segments), aInv(segments);
        for (std::size_t k = 0; k < segments; ++k) {
            a[k] = rateToRotvecDot(rotvecs[k]);
            aInv[k] = rotvecDotToRate(rotvecs[k]);
        }
        const Vec3 first = rates.front();
        // During the iteration rates[j] holds the rate at key j + 1 (the last entry stays
        // the end rate), as in scipy.
        std::vector<Mat3> lower(m), upper(m);
        std::vector<double> diagonal(m);
        std::vector<Vec3> b0(m);
        for (std::size_t j = 0; j < m; ++j) {
            lower[j] = 2.0 * aInv[j] / dt[j];
            upper[j] = 2.0 * a[j + 1] / dt[j + 1];
            diagonal[j] = 4.0 * (1.0 / dt[j] + 1.0 / dt[j + 1]);
            b0[j] = 6.0 * (rotvecs[j] / (dt[j] * dt[j]) + rotvecs[j + 1] / (dt[j + 1] * dt[j + 1]));
        }
        b0.front() -= lower.front() * first;
        b0.back() -= upper.back() * rates.back();
        const BlockTridiagonal system(lower, diagonal, upper);
        std::vector<Vec3> b(m);
        constexpr int kMaxIterations = 10;
        constexpr double kTolerance = 1e-9;
        double lastChange = 0.0;
        for (int iteration = 0; iteration < kMaxIterations; ++iteration) {
            for (std::size_t j = 0; j < m; ++j)
                b[j] = b0[j] - nonlinearTerm(rotvecs[j], a[j] * rates[j]);
            const std::vector<Vec3> solution = system.solve(b);
            bool converged = true;
            lastChange = 0.0;
            for (std::size_t j = 0; j < m; ++j) {
                for (int e = 0; e < 3; ++e) {
                    const double step = std::abs(solution[j][e] - rates[j][e]);
                    const double scale = 1.0 + std::abs(solution[j][e]);
                    converged = converged && step < kTolerance * scale;
                    lastChange = std::max(lastChange, step / scale);
                }
                rates[j] = solution[j];
            }
            if (converged)
                break;
        }
        for (std::size_t k = 0; k < segments; ++k)
            rotvecsDot[k] = a[k] * rates[k];
        rates.insert(rates.begin(), first);
        rates.pop_back();
        return lastChange;
    }

    /// A closed spline: the interior equations at every key, the seam included (key
    /// segments ≡ key 0), so the system is block-cyclic. x_0 is split off: the other rows
    /// are block-tridiagonal in x_1 .. x_{m-1} with x_0 on the right (x_k = P_k - Q_k x_0),
    /// and row 0 then gives x_0. Same iteration, initial guess (the mean rate of the segment
    /// arriving at each key) and stopping rule as the open spline.
    static double solvePeriodic(const std::vector<double>& dt, const std::vector<Vec3>& rotvecs,
                                std::vector<Vec3>& rates, std::vector<Vec3>& rotvecsDot) {
        const std::size_t m = dt.size();  // unknowns: the rates at keys 0 .. m-1
        std::vector<Mat3> a(m), aInv(m), lower(m), upper(m);
        std::vector<double> diagonal(m);
        std::vector<Vec3> b0(m), omega(m);
        for (std::size_t k = 0; k < m; ++k) {
            a[k] = rateToRotvecDot(rotvecs[k]);
            aInv[k] = rotvecDotToRate(rotvecs[k]);
        }
        for (std::size_t k = 0; k < m; ++k) {
            const std::size_t p = (k + m - 1) % m;  // the segment arriving at key k
            lower[k] = 2.0 * aInv[p] / dt[p];
            upper[k] = 2.0 * a[k] / dt[k];
            diagonal[k] = 4.0 * (1.0 / dt[p] + 1.0 / dt[k]);
            b0[k] = 6.0 * (rotvecs[p] / (dt[p] * dt[p]) + rotvecs[k] / (dt[k] * dt[k]));
            omega[k] = rotvecs[p] / dt[p];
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
        std::vector<Vec3> b(m), bInner(m - 1), solution(m);
        constexpr int kMaxIterations = 10;
        constexpr double kTolerance = 1e-9;
        double lastChange = 0.0;
        for (int iteration = 0; iteration < kMaxIterations; ++iteration) {
            for (std::size_t k = 0; k < m; ++k) {
                const std::size_t p = (k + m - 1) % m;
                b[k] = b0[k] - nonlinearTerm(rotvecs[p], a[p] * omega[k]);
            }
            std::copy(b.begin() + 1, b.end(), bInner.begin());
            const std::vector<Vec3> particular = inner.solve(bInner);
            solution[0] =
                schurInverse * (b[0] - lower[0] * particular[m - 2] - upper[0] * particular[0]);
            for (std::size_t k = 1; k < m; ++k)
                solution[k] = particular[k - 1] - qBlock(k) * solution[0];
            bool converged = true;
            lastChange = 0.0;
            for (std::size_t k = 0; k < m; ++k) {
                for (int e = 0; e < 3; ++e) {
                    const double step = std::abs(solution[k][e] - omega[k][e]);
                    const double scale = 1.0 + std::abs(solution[k][e]);
                    converged = converged && step < kTolerance * scale;
                    lastChange = std::max(lastChange, step / scale);
                }
            }
            omega = solution;
            if (converged)
                break;
        }
        for (std::size_t k = 0; k < m; ++k) {
            rates[k] = omega[k];
            rotvecsDot[k] = a[k] * omega[(k + 1) % m];
        }
        return lastChange;
    }

    /// The iteration stops after 10 steps, converged (a last step below 1e-9 relative) or
    /// not, as scipy's does. When it diverges, each step multiplies the rates (a relative
    /// step of about 1); a slowly converging one moves them by far less than this.
    static constexpr double kSettledChange = 1e-3;

    std::vector<Quat> keys_;
    std::vector<double> durations_;
    std::vector<Vec3> cubic_, quadratic_, linear_;
    bool settled_ = true;
};

/// The largest alpha in [0, 1] with |alpha a - b| <= cap, given |b| < cap (so alpha = 0
/// qualifies and the feasible alphas form an interval containing it).
double largestScaleWithin(const Vec3& a, const Vec3& b, double cap) {
    const double aa = glm::dot(a, a);
    if (aa == 0.0)
        return 1.0;
    const double ab = glm::dot(a, b);
    const double discriminant = ab * ab - aa * (glm::dot(b, b) - cap * cap);
    return std::clamp((ab + std::sqrt(std::max(0.0, discriminant))) / aa, 0.0, 1.0);
}

}  // namespace

namespace {

/// What a key's tangent depends on: the log chords to its neighbours, L0 = log(q_{i-1}
/// q_i^-1) and L1 = log(q_{i+1} q_i^-1), and the intervals either side. Interior keys only;
/// on a closed track the first and last keys (the same pose) are interior too, with the
/// second-last and the second key as neighbours.
struct KeyContext {
    bool interior = false;
    Vec3 l0{0.0}, l1{0.0};
    double d0 = 1.0, d1 = 1.0;
};

std::vector<KeyContext> keyContexts(const std::vector<double>& t, const std::vector<Quat>& q,
                                    TrackEnds ends) {
    const std::size_t n = q.size();
    std::vector<KeyContext> keys(n);
    const auto chord = [](const Quat& from, Quat to) {
        if (dot(from, to) < 0.0)
            to = -to;  // only at the seam: the aligned keys already agree in sign
        return vectorPart(log(to * conjugate(from)));
    };
    for (std::size_t i = 0; i < n; ++i) {
        const bool seam = ends == TrackEnds::Closed && n >= 3 && (i == 0 || i + 1 == n);
        if (!seam && (i == 0 || i + 1 == n))
            continue;
        const std::size_t previous = i == 0 ? n - 2 : i - 1;
        const std::size_t next = i + 1 == n ? 1 : i + 1;
        KeyContext& k = keys[i];
        k.interior = true;
        k.l0 = chord(q[i], q[previous]);
        k.l1 = chord(q[i], q[next]);
        k.d0 = i == 0 ? t[n - 1] - t[n - 2] : t[i] - t[i - 1];
        k.d1 = i + 1 == n ? t[1] - t[0] : t[i + 1] - t[i];
    }
    return keys;
}

/// SQUAD control points that give each interior key i the half angular velocities (log
/// rates per second) outRate[i] leaving it and inRate[i] arriving, each scaled by the
/// largest alpha_i in [0, 1] that keeps the control rotations within the limit (see
/// TimedControlPoints). On a closed track the seam's two keys share one alpha.
TimedControlPoints controlPointsForRates(const std::vector<Quat>& q,
                                         const std::vector<KeyContext>& keys,
                                         const std::vector<Vec3>& outRate,
                                         const std::vector<Vec3>& inRate) {
    const std::size_t n = q.size();
    TimedControlPoints c;
    c.outgoing = q;
    c.incoming = q;
    c.target.assign(n, Vec3(0.0));
    c.achieved.assign(n, Vec3(0.0));
    std::vector<double>& alpha = c.scale;
    alpha.assign(n, 1.0);
    for (std::size_t i = 0; i < n; ++i) {
        const KeyContext& k = keys[i];
        if (!k.interior)
            continue;
        // The control rotations X+ = (alpha v+ d1 - L1) / 2 and X- = (-alpha v- d0 - L0) / 2
        // must stay within the principal range of log; alpha < 1 is the fallback.
        alpha[i] = std::min(
            largestScaleWithin(outRate[i] * k.d1 / 2.0, k.l1 / 2.0, kSquadTimedControlLimit),
            largestScaleWithin(-inRate[i] * k.d0 / 2.0, k.l0 / 2.0, kSquadTimedControlLimit));
        c.target[i] = 2.0 * outRate[i];
    }
    const bool closed = keys.front().interior;
    if (closed)
        alpha.front() = alpha.back() = std::min(alpha.front(), alpha.back());
    const auto place = [&](std::size_t i) {
        const KeyContext& k = keys[i];
        c.achieved[i] = 2.0 * alpha[i] * outRate[i];
        c.outgoing[i] = exp(pure((alpha[i] * outRate[i] * k.d1 - k.l1) / 2.0)) * q[i];
        c.incoming[i] = exp(pure((-alpha[i] * inRate[i] * k.d0 - k.l0) / 2.0)) * q[i];
    };
    for (std::size_t i = 0; i < n; ++i) {
        if (keys[i].interior)
            place(i);
    }
    // Inside a segment the outer blend slerps from the key arc to the control arc as given;
    // if the two came antipodal the blend would turn round there and the curve jump. Keep
    // them within the same limit across each segment, shrinking the tangents at its keys.
    const auto segmentStaysWithin = [&](std::size_t i) {
        const Arc keyArc(q[i], q[i + 1]), controlArc(c.outgoing[i], c.incoming[i + 1]);
        // The probes need not run when the two arcs' points at the same h cannot be that
        // far apart. The angle on the unit sphere is a metric, so at h they are at most
        // h (theta_k + theta_c) + |q_i s_i+| apart (through the segment's start) and
        // (1 - h) (theta_k + theta_c) + |q_i+1 s_i+1-| (through its end): never more than
        // the mean of the two. Arcs near a half turn are left to the probes (their points
        // are the least exact). On a long path of close keys this skips almost every
        // segment, with the probes' own answer: the probes were most of the time to build
        // squad-timed's and tcb's tracks, a tenth of `check`'s.
        if (keyArc.theta < 0.5 * kPi && controlArc.theta < 0.5 * kPi) {
            const double bound =
                0.5 * (arcAngle(q[i], c.outgoing[i]) + arcAngle(q[i + 1], c.incoming[i + 1]) +
                       keyArc.theta + controlArc.theta);
            if (bound < kSquadTimedControlLimit - 1e-6)
                return true;
        }
        constexpr int kProbes = 64;
        for (int j = 1; j < kProbes; ++j) {
            const double h = static_cast<double>(j) / kProbes;
            if (arcAngle(keyArc.at(h), controlArc.at(h)) > kSquadTimedControlLimit)
                return false;
        }
        return true;
    };
    // Each pass shrinks by 0.8 the tangents at both keys of every segment that leaves the
    // limit (which also changes the neighbouring segments, hence the passes); after 40
    // passes (0.8^40 ~ 1e-4) the keys still involved get alpha = 0, where the control
    // points lie on the key arcs' great circles, well within the limit.
    constexpr int kPasses = 40;
    for (int pass = 0; pass <= kPasses; ++pass) {
        bool changed = false;
        for (std::size_t i = 0; i + 1 < n; ++i) {
            if (segmentStaysWithin(i))
                continue;
            for (std::size_t k : {i, i + 1}) {
                if (!keys[k].interior)
                    continue;
                alpha[k] = pass == kPasses ? 0.0 : 0.8 * alpha[k];
                if (closed && (k == 0 || k + 1 == n)) {
                    alpha.front() = alpha.back() = alpha[k];
                    place(0);
                    place(n - 1);
                } else {
                    place(k);
                }
                changed = true;
            }
        }
        if (!changed)
            break;
    }
    return c;
}

}  // namespace

TimedControlPoints squadTimedControlPoints(const std::vector<double>& t, const std::vector<Quat>& q,
                                           TrackEnds ends) {
    const std::vector<KeyContext> keys = keyContexts(t, q, ends);
    std::vector<Vec3> rate(q.size(), Vec3(0.0));
    for (std::size_t i = 0; i < q.size(); ++i) {
        const KeyContext& k = keys[i];
        // Half the Bessel angular velocity (log rate per second) at the key.
        if (k.interior)
            rate[i] = (k.d1 * (-k.l0) / k.d0 + k.d0 * k.l1 / k.d1) / (k.d0 + k.d1);
    }
    return controlPointsForRates(q, keys, rate, rate);
}

TimedControlPoints tcbControlPoints(const std::vector<double>& t, const std::vector<Quat>& q,
                                    const std::vector<TcbParameters>& tcb, TrackEnds ends) {
    const std::size_t n = q.size();
    const std::vector<KeyContext> keys = keyContexts(t, q, ends);
    std::vector<Vec3> out(n, Vec3(0.0)), in(n, Vec3(0.0));
    for (std::size_t i = 0; i < n; ++i) {
        const KeyContext& k = keys[i];
        if (!k.interior)
            continue;
        // On a closed track the last key is the first: it takes the first key's parameters.
        const std::size_t own = k.interior && i + 1 == n && keys.front().interior ? 0 : i;
        const TcbParameters p = own < tcb.size() ? tcb[own] : TcbParameters{};
        const double d0 = k.d0, d1 = k.d1;
        const Vec3 chord0 = -k.l0;  // D0
        const Vec3 chord1 = k.l1;   // D1
        const KochanekBartelsWeights w = kochanekBartelsWeights(p);
        // Per-segment tangents (log change per unit h) scaled to each side's interval
        // (Kochanek & Bartels' adjustment for uneven spacing), then per second.
        out[i] = (w.outgoingFromPrevious * chord0 + w.outgoingFromNext * chord1) * 2.0 / (d0 + d1);
        in[i] = (w.incomingFromPrevious * chord0 + w.incomingFromNext * chord1) * 2.0 / (d0 + d1);
    }
    return controlPointsForRates(q, keys, out, in);
}

TimedControlPoints tcbControlPoints(const OrientationKeys& keys,
                                    const std::vector<TcbParameters>& tcb, TrackEnds ends) {
    validateKeys(keys.times, keys.rotations.size());
    return tcbControlPoints(keys.times, alignedKeys(keys.rotations), tcb, ends);
}

TimedControlPoints squadTimedControlPoints(const OrientationKeys& keys, TrackEnds ends) {
    validateKeys(keys.times, keys.rotations.size());
    return squadTimedControlPoints(keys.times, alignedKeys(keys.rotations), ends);
}

namespace {}  // namespace

const EnumNames<OrientationMode>& orientationModeNames() {
    static const EnumNames<OrientationMode> names{
        {OrientationMode::Squad, "squad"},   {OrientationMode::SquadTimed, "squad-timed"},
        {OrientationMode::Spline, "spline"}, {OrientationMode::Tcb, "tcb"},
        {OrientationMode::Slerp, "slerp"},   {OrientationMode::Nlerp, "nlerp"},
        {OrientationMode::Euler, "euler"},   {OrientationMode::LookAt, "look-at"}};
    return names;
}

std::string_view toString(OrientationMode mode) {
    return orientationModeNames().nameOf(mode);
}

const std::vector<OrientationMode>& allOrientationModes() {
    static const std::vector<OrientationMode> modes = orientationModeNames().values();
    return modes;
}

bool parseOrientationMode(std::string_view name, OrientationMode& mode) {
    const std::optional<OrientationMode> parsed = orientationModeNames().parse(name);
    if (parsed)
        mode = *parsed;
    return parsed.has_value();
}

std::size_t OrientationTrack::segmentAt(double t) const {
    // upper_bound finds the first key after t; a t exactly on a key belongs to the
    // segment starting there (the last key belongs to the last segment).
    const auto it = std::upper_bound(times_.begin(), times_.end(), t);
    const std::size_t after = static_cast<std::size_t>(it - times_.begin());
    return std::clamp<std::size_t>(after == 0 ? 0 : after - 1, 0, times_.size() - 2);
}

Vec3 OrientationTrack::angularVelocity(double t, Side side) const {
    t = std::clamp(t, startTime(), endTime());
    const std::size_t seg =
        segmentAt(side == Side::Before && t > startTime() ? std::nextafter(t, startTime()) : t);
    const double h = 1e-5 * (times_[seg + 1] - times_[seg]);
    if (side == Side::Central && t - h >= startTime() && t + h <= endTime()) {
        return worldDelta(at(t - h), at(t + h)) / (2.0 * h);
    }
    const bool forward = side == Side::After || (side == Side::Central && t - h < startTime());
    const double s = forward ? h : -h;
    // Second-order one-sided difference: (4 f(s) - f(2s)) / (2s), with f(0) = 0.
    const Quat q0 = at(t);
    return (4.0 * worldDelta(q0, at(t + s)) - worldDelta(q0, at(t + 2.0 * s))) / (2.0 * s);
}

Vec3 OrientationTrack::angularAcceleration(double t, Side side) const {
    t = std::clamp(t, startTime(), endTime());
    const std::size_t seg =
        segmentAt(side == Side::Before && t > startTime() ? std::nextafter(t, startTime()) : t);
    const double h = 1e-3 * (times_[seg + 1] - times_[seg]);
    if (side == Side::Central && t - h >= startTime() && t + h <= endTime()) {
        return (angularVelocity(t + h) - angularVelocity(t - h)) / (2.0 * h);
    }
    const bool forward = side == Side::After || (side == Side::Central && t - h < startTime());
    const double s = forward ? h : -h;
    const Side inner = forward ? Side::After : Side::Before;
    const Vec3 w0 = angularVelocity(t, inner);
    return (4.0 * (angularVelocity(t + s, inner) - w0) -
            (angularVelocity(t + 2.0 * s, inner) - w0)) /
           (2.0 * s);
}

std::vector<Quat> alignHemispheres(std::vector<Quat> rotations) {
    for (std::size_t i = 1; i < rotations.size(); ++i) {
        if (dot(rotations[i - 1], rotations[i]) < 0.0)
            rotations[i] = -rotations[i];
    }
    return rotations;
}

std::vector<Quat> squadControlPoints(const std::vector<Quat>& q) {
    std::vector<Quat> s = q;
    for (std::size_t i = 1; i + 1 < q.size(); ++i) {
        const Quat inv = conjugate(q[i]);
        const Quat sum = log(q[i + 1] * inv) + log(q[i - 1] * inv);
        s[i] = exp(sum * -0.25) * q[i];
    }
    return s;
}

Quat squad(const Quat& q0, const Quat& q1, const Quat& s0, const Quat& s1, double h) {
    return slerpNoFlip(slerpNoFlip(q0, q1, h), slerpNoFlip(s0, s1, h), 2.0 * h * (1.0 - h));
}

std::unique_ptr<OrientationTrack> makeOrientationTrack(OrientationMode mode,
                                                       const OrientationKeys& keys,
                                                       TrackEnds ends) {
    validateKeys(keys.times, keys.rotations.size());
    std::vector<Quat> aligned = alignedKeys(keys.rotations);

    switch (mode) {
        case OrientationMode::Slerp:
        case OrientationMode::Nlerp:
            return std::make_unique<SlerpTrack>(keys.times, std::move(aligned),
                                                mode == OrientationMode::Nlerp);
        case OrientationMode::Squad: {
            std::vector<Quat> s = squadControlPoints(aligned);
            const std::vector<KeyContext> contexts = keyContexts(keys.times, aligned, ends);
            for (std::size_t i : {std::size_t{0}, aligned.size() - 1}) {
                if (contexts[i].interior)
                    s[i] = exp(pure((contexts[i].l0 + contexts[i].l1) * -0.25)) * aligned[i];
            }
            return std::make_unique<SquadTrack>(keys.times, aligned, s, s);
        }
        case OrientationMode::SquadTimed: {
            const TimedControlPoints c = squadTimedControlPoints(keys.times, aligned, ends);
            return std::make_unique<SquadTrack>(keys.times, aligned, c.outgoing, c.incoming);
        }
        case OrientationMode::Spline:
            return makeSplineTrack(keys, ends);
        case OrientationMode::Tcb:
            return makeTcbTrack(keys, {}, ends);
        case OrientationMode::Euler:
        case OrientationMode::LookAt:
            break;
    }
    throw std::invalid_argument("makeOrientationTrack: mode '" + std::string(toString(mode)) +
                                "' is not a quaternion track");
}

std::unique_ptr<OrientationTrack> makeTcbTrack(const OrientationKeys& keys,
                                               const std::vector<TcbParameters>& tcb,
                                               TrackEnds ends) {
    validateKeys(keys.times, keys.rotations.size());
    if (!tcb.empty() && tcb.size() != keys.rotations.size())
        throw std::invalid_argument("tcb parameters and keys differ in count");
    const std::vector<Quat> aligned = alignedKeys(keys.rotations);
    const TimedControlPoints c = tcbControlPoints(keys.times, aligned, tcb, ends);
    return std::make_unique<SquadTrack>(keys.times, aligned, c.outgoing, c.incoming);
}

std::unique_ptr<OrientationTrack> makeSplineTrack(const OrientationKeys& keys, TrackEnds ends) {
    validateKeys(keys.times, keys.rotations.size());
    return std::make_unique<SplineTrack>(keys.times, alignedKeys(keys.rotations),
                                         ends == TrackEnds::Closed && keys.times.size() >= 3);
}

bool splineSolvable(const OrientationKeys& keys, TrackEnds ends) {
    validateKeys(keys.times, keys.rotations.size());
    return SplineTrack(keys.times, alignedKeys(keys.rotations),
                       ends == TrackEnds::Closed && keys.times.size() >= 3)
        .settled();
}

std::unique_ptr<OrientationTrack> makeEulerTrack(const EulerKeys& keys) {
    validateKeys(keys.times, keys.angles.size());
    return std::make_unique<EulerTrack>(keys);
}

}  // namespace flypath
