#include "rotation/euler.h"

#include <cmath>
#include <limits>

namespace flypath {

namespace {

constexpr const char* kSequenceNames[] = {"XYZ", "XZY", "YXZ", "YZX", "ZXY", "ZYX",
                                          "XYX", "XZX", "YXY", "YZY", "ZXZ", "ZYZ"};

/// Middle angles closer than this to their limit (radians) count as gimbal lock.
/// The same threshold as scipy's.
constexpr double kGimbalEpsilon = 1e-7;

Quat axisRotation(int axis, double radians) {
    Vec3 a(0.0);
    a[axis] = 1.0;
    return quatFromAxisAngle(a, radians);
}

/// Wraps an angle in degrees to (-180, 180].
double wrap180(double deg) {
    double r = std::fmod(deg, 360.0);
    if (r <= -180.0)
        r += 360.0;
    if (r > 180.0)
        r -= 360.0;
    return r;
}

/// The angle equal to `deg` modulo 360 that is nearest to `target`.
double nearestEquivalent(double deg, double target) {
    return target + wrap180(deg - target);
}

/// Bernardes & Viollet, "Quaternion to Euler angles conversion: a direct, general and
/// computationally efficient method", PLoS ONE 17(11), 2022: the method scipy uses.
/// Formulated for extrinsic sequences; intrinsic ones reverse the axes and the angles.
/// Returns radians, each in [-pi, pi].
glm::dvec3 decompose(const EulerSequence& seq, const Quat& q) {
    int i = seq.intrinsic ? seq.axes[2] : seq.axes[0];
    const int j = seq.axes[1];
    int k = seq.intrinsic ? seq.axes[0] : seq.axes[2];
    const bool symmetric = i == k;
    if (symmetric)
        k = 3 - i - j;
    const int sign = (i - j) * (j - k) * (k - i) / 2;  // Levi-Civita symbol of (i, j, k)

    const double qv[4] = {q.x, q.y, q.z, q.w};  // indices 0..2 are the axes, 3 the real part
    double a, b, c, d;
    if (symmetric) {
        a = qv[3];
        b = qv[i];
        c = qv[j];
        d = qv[k] * sign;
    } else {
        a = qv[3] - qv[j];
        b = qv[i] + qv[k] * sign;
        c = qv[j] + qv[3];
        d = qv[k] * sign - qv[i];
    }

    const int first = seq.intrinsic ? 2 : 0;
    const int third = seq.intrinsic ? 0 : 2;
    glm::dvec3 angles(0.0);
    angles[1] = 2.0 * std::atan2(std::hypot(c, d), std::hypot(a, b));
    const int lockCase = std::abs(angles[1]) <= kGimbalEpsilon         ? 1
                         : std::abs(angles[1] - kPi) <= kGimbalEpsilon ? 2
                                                                       : 0;
    const double halfSum = std::atan2(b, a);
    const double halfDiff = std::atan2(d, c);
    if (lockCase == 0) {
        angles[first] = halfSum - halfDiff;
        angles[third] = halfSum + halfDiff;
    } else {
        // Only the sum (or difference) of the outer angles is defined: the last angle as
        // written is set to 0 and the first takes the whole rotation.
        angles[2] = 0.0;
        angles[0] = lockCase == 1 ? 2.0 * halfSum : 2.0 * halfDiff * (seq.intrinsic ? 1.0 : -1.0);
    }
    if (!symmetric) {
        angles[third] *= sign;
        angles[1] -= kPi / 2.0;
    }
    for (int n = 0; n < 3; ++n) {
        if (angles[n] < -kPi)
            angles[n] += 2.0 * kPi;
        if (angles[n] > kPi)
            angles[n] -= 2.0 * kPi;
    }
    return angles;
}

/// The rotation applied last in world terms, as a quaternion: the third written axis for
/// intrinsic sequences is innermost (rightmost), for extrinsic outermost (leftmost).
Quat withoutThirdAngle(const EulerSequence& seq, const Quat& q, double thirdRadians) {
    const Quat third = axisRotation(seq.axes[2], thirdRadians);
    return seq.intrinsic ? q * conjugate(third) : conjugate(third) * q;
}

double squaredDistance(const EulerAngles& a, const EulerAngles& b) {
    const EulerAngles d = a - b;
    return glm::dot(d, d);
}

EulerAngles shiftedNear(const EulerAngles& angles, const EulerAngles& target) {
    return EulerAngles(nearestEquivalent(angles[0], target[0]),
                       nearestEquivalent(angles[1], target[1]),
                       nearestEquivalent(angles[2], target[2]));
}

}  // namespace

std::string EulerSequence::name() const {
    std::string s;
    for (int axis : axes)
        s += static_cast<char>((intrinsic ? 'X' : 'x') + axis);
    return s;
}

std::optional<EulerSequence> parseEulerSequence(std::string_view name) {
    for (const EulerSequence& seq : allEulerSequences()) {
        if (seq.name() == name)
            return seq;
    }
    return std::nullopt;
}

const std::vector<EulerSequence>& allEulerSequences() {
    static const std::vector<EulerSequence> sequences = [] {
        std::vector<EulerSequence> all;
        for (bool intrinsic : {true, false}) {
            for (const char* name : kSequenceNames) {
                EulerSequence seq;
                seq.intrinsic = intrinsic;
                for (int n = 0; n < 3; ++n)
                    seq.axes[n] = name[n] - 'X';
                all.push_back(seq);
            }
        }
        return all;
    }();
    return sequences;
}

Quat quatFromEuler(const EulerSequence& seq, const EulerAngles& deg) {
    const Quat r0 = axisRotation(seq.axes[0], radians(deg[0]));
    const Quat r1 = axisRotation(seq.axes[1], radians(deg[1]));
    const Quat r2 = axisRotation(seq.axes[2], radians(deg[2]));
    // Intrinsic: rotate about the moving axes, R = R0 R1 R2. Extrinsic: about the fixed
    // world axes, the first rotation applied first, R = R2 R1 R0.
    return normalize(seq.intrinsic ? r0 * r1 * r2 : r2 * r1 * r0);
}

EulerAngles eulerFromQuat(const EulerSequence& seq, const Quat& q,
                          const std::optional<EulerAngles>& nearest) {
    const glm::dvec3 rad = decompose(seq, normalize(q));
    const EulerAngles primary(degrees(rad[0]), degrees(rad[1]), degrees(rad[2]));
    if (!nearest)
        return primary;

    const EulerAngles& target = *nearest;
    // Every rotation away from gimbal lock has exactly two triples modulo 360:
    // (a, b, c) and (a + 180, 180 - b, c + 180) for Tait-Bryan sequences,
    // (a + 180, -b, c + 180) for proper Euler sequences.
    const EulerAngles alternative(
        primary[0] + 180.0, seq.isProper() ? -primary[1] : 180.0 - primary[1], primary[2] + 180.0);
    EulerAngles best = shiftedNear(primary, target);
    const EulerAngles other = shiftedNear(alternative, target);
    if (squaredDistance(other, target) < squaredDistance(best, target))
        best = other;

    // Near gimbal lock the split between the outer angles is (almost) free: keeping the
    // third angle at the target's gives a continuous unwrapping. Used when it reproduces q.
    const Quat rest = withoutThirdAngle(seq, normalize(q), radians(target[2]));
    const glm::dvec3 restRad = decompose(seq, rest);
    const EulerAngles held(degrees(restRad[0]), degrees(restRad[1]), target[2]);
    if (angleBetween(quatFromEuler(seq, held), q) < 1e-9) {
        for (const EulerAngles& candidate :
             {held, EulerAngles(held[0] + 180.0, seq.isProper() ? -held[1] : 180.0 - held[1],
                                held[2] + 180.0)}) {
            const EulerAngles c = shiftedNear(candidate, target);
            if (angleBetween(quatFromEuler(seq, c), q) < 1e-9 &&
                squaredDistance(c, target) < squaredDistance(best, target)) {
                best = c;
            }
        }
    }
    return best;
}

double gimbalLockDistanceDegrees(const EulerSequence& seq, const EulerAngles& angles) {
    // Tait-Bryan sequences lock at a middle angle of +-90, proper ones at 0 and 180.
    const double offset = seq.isProper() ? 0.0 : 90.0;
    const double m = std::fmod(std::abs(angles[1] - offset), 180.0);
    return std::min(m, 180.0 - m);
}

}  // namespace flypath
