#pragma once
/// Quaternion math on GLM's double-precision types.
///
/// Conventions (README, "Conventions"): unit quaternions written [w, x, y, z];
/// q rotates camera-local axes into world axes, using the standard
/// column-vector rotation-matrix formula. Frames are POV-Ray's left-handed
/// one (+x right, +y up, +z forward); the formulas do not depend on handedness.
///
/// GLM's own `glm::exp` drops the real part (upstream #988) and `glm::mix`
/// never takes the shorter arc, so the interpolation here is written out.

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

namespace flypath {

using Vec3 = glm::dvec3;
using Mat3 = glm::dmat3;
using Quat = glm::dquat;  ///< Constructed as Quat(w, x, y, z).

constexpr double kPi = 3.14159265358979323846;
inline double degrees(double radians) {
    return radians * (180.0 / kPi);
}
inline double radians(double degrees) {
    return degrees * (kPi / 180.0);
}

/// Identity rotation [1, 0, 0, 0].
inline Quat identityQuat() {
    return Quat(1.0, 0.0, 0.0, 0.0);
}

/// Inline: SQUAD's outer blend takes one per sample.
inline double dot(const Quat& a, const Quat& b) {
    return a.w * b.w + a.x * b.x + a.y * b.y + a.z * b.z;
}
Quat conjugate(const Quat& q);
/// Multiplicative inverse; for unit quaternions equal to the conjugate.
Quat inverse(const Quat& q);
Quat normalize(const Quat& q);
double norm(const Quat& q);

/// Natural logarithm. For a unit quaternion this is the pure quaternion
/// [0, axis * angle/2]; in general [log|q|, v/|v| * acos(w/|q|)].
Quat log(const Quat& q);
/// Exponential, including the real part: exp([w, v]) = e^w [cos|v|, v/|v| sin|v|].
Quat exp(const Quat& q);
/// q^t = exp(t log q), for unit q.
Quat pow(const Quat& q, double t);

/// Spherical linear interpolation along the shorter arc: b is negated when
/// dot(a, b) < 0 (at dot == 0, a 180-degree turn, b is kept as given, so the
/// answer is deterministic). Uses the sin-ratio formula, and a Taylor series
/// for the weights at small angles so that there is no visible jump.
Quat slerp(const Quat& a, const Quat& b, double t);
/// Slerp without the shortest-arc flip: follows the arc from a to b as written.
Quat slerpNoFlip(const Quat& a, const Quat& b, double t);
/// Normalized linear interpolation along the shorter arc.
Quat nlerp(const Quat& a, const Quat& b, double t);

/// The angle in radians of the great-circle arc from a to b on the unit sphere, in
/// [0, pi], without the shortest-arc flip (the arc slerpNoFlip follows).
double arcAngle(const Quat& a, const Quat& b);

/// The rotation angle in radians, in [0, pi], of the relative rotation a^-1 b.
double angleBetween(const Quat& a, const Quat& b);

/// Rotation by `radians` about `axis` (need not be unit; must be non-zero).
Quat quatFromAxisAngle(const Vec3& axis, double radians);
/// The rotation vector (axis * angle, angle in [0, pi]) of q.
Vec3 rotationVector(const Quat& q);

/// Rotates a vector: q v q^-1.
Vec3 rotate(const Quat& q, const Vec3& v);
/// The rotation matrix; its columns are the images of the local x, y, z axes.
Mat3 toMatrix(const Quat& q);
Quat quatFromMatrix(const Mat3& m);

/// The camera orientation that looks along `forward` (local +z) with local +y
/// as close to `up` as possible. Both must be non-zero and not parallel.
Quat lookRotation(const Vec3& forward, const Vec3& up);

}  // namespace flypath
