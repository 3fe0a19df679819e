#include "rotation/quaternion.h"

#include <cmath>

namespace flypath {

namespace {

Vec3 vectorPart(const Quat& q) {
    return Vec3(q.x, q.y, q.z);
}

Quat scaled(const Quat& q, double s) {
    return Quat(q.w * s, q.x * s, q.y * s, q.z * s);
}

Quat added(const Quat& a, const Quat& b) {
    return Quat(a.w + b.w, a.x + b.x, a.y + b.y, a.z + b.z);
}

/// sin(k theta) / sin(theta), with a series near theta = 0 where the ratio tends to k.
/// The series and the direct formula agree to ~1e-17 at the switch, so there is no jump.
double sinRatio(double k, double theta) {
    if (theta < 1e-6) {
        const double t2 = theta * theta;
        return k * (1.0 - (k * k - 1.0) * t2 / 6.0);
    }
    return std::sin(k * theta) / std::sin(theta);
}

/// Slerp along the arc from a to b as given. For a == -b the arc is undefined;
/// the answer is then a rotated towards a quaternion orthogonal to it, so the result
/// stays deterministic and unit.
Quat slerpAlongArc(const Quat& a, Quat b, double t) {
    const double theta = arcAngle(a, b);
    if (kPi - theta < 1e-12) {
        b = Quat(-a.z, a.y, -a.x, a.w);  // (w,x,y,z) -> orthogonal: dot(a, b) == 0
        const double half = kPi / 2.0 * t;
        return normalize(added(scaled(a, std::cos(half)), scaled(b, std::sin(half))));
    }
    const double wa = sinRatio(1.0 - t, theta);
    const double wb = sinRatio(t, theta);
    return normalize(added(scaled(a, wa), scaled(b, wb)));
}

}  // namespace

// 2 atan2(|a - b|, |a + b|) stays accurate where acos(dot) loses half its digits.
double arcAngle(const Quat& a, const Quat& b) {
    const double dw = a.w - b.w, dx = a.x - b.x, dy = a.y - b.y, dz = a.z - b.z;
    const double sw = a.w + b.w, sx = a.x + b.x, sy = a.y + b.y, sz = a.z + b.z;
    const double diff = std::sqrt(dw * dw + dx * dx + dy * dy + dz * dz);
    const double sum = std::sqrt(sw * sw + sx * sx + sy * sy + sz * sz);
    return 2.0 * std::atan2(diff, sum);
}

Quat conjugate(const Quat& q) {
    return Quat(q.w, -q.x, -q.y, -q.z);
}

double norm(const Quat& q) {
    return std::sqrt(dot(q, q));
}

Quat inverse(const Quat& q) {
    return scaled(conjugate(q), 1.0 / dot(q, q));
}

Quat normalize(const Quat& q) {
    return scaled(q, 1.0 / norm(q));
}

Quat log(const Quat& q) {
    const double n = norm(q);
    const Vec3 v = vectorPart(q);
    const double s = glm::length(v);
    const double theta = std::atan2(s, q.w);  // angle of q / |q| from the real axis
    if (s == 0.0) {
        // Real quaternion. For negative w the axis is undefined: choose +x (log(-1) = pi i).
        return q.w >= 0.0 ? Quat(std::log(n), 0.0, 0.0, 0.0) : Quat(std::log(n), kPi, 0.0, 0.0);
    }
    const Vec3 u = v * (theta / s);
    return Quat(std::log(n), u.x, u.y, u.z);
}

Quat exp(const Quat& q) {
    const Vec3 v = vectorPart(q);
    const double theta = glm::length(v);
    const double scale = std::exp(q.w);
    // sin(theta) / theta by its series near 0, where the quotient loses precision.
    const double sinc = theta < 1e-4 ? 1.0 - theta * theta / 6.0 : std::sin(theta) / theta;
    const Vec3 u = v * (scale * sinc);
    return Quat(scale * std::cos(theta), u.x, u.y, u.z);
}

Quat pow(const Quat& q, double t) {
    return exp(scaled(log(q), t));
}

Quat slerp(const Quat& a, const Quat& b, double t) {
    return slerpAlongArc(a, dot(a, b) < 0.0 ? scaled(b, -1.0) : b, t);
}

Quat slerpNoFlip(const Quat& a, const Quat& b, double t) {
    return slerpAlongArc(a, b, t);
}

Quat nlerp(const Quat& a, const Quat& b, double t) {
    const Quat bb = dot(a, b) < 0.0 ? scaled(b, -1.0) : b;
    return normalize(added(scaled(a, 1.0 - t), scaled(bb, t)));
}

double angleBetween(const Quat& a, const Quat& b) {
    const Quat bb = dot(a, b) < 0.0 ? scaled(b, -1.0) : b;
    return 2.0 * arcAngle(a, bb);
}

Quat quatFromAxisAngle(const Vec3& axis, double radians) {
    const Vec3 n = glm::normalize(axis);
    const double s = std::sin(radians / 2.0);
    return Quat(std::cos(radians / 2.0), n.x * s, n.y * s, n.z * s);
}

Vec3 rotationVector(const Quat& q) {
    const Quat l = log(q.w < 0.0 ? scaled(q, -1.0) : q);
    return 2.0 * vectorPart(l);
}

Vec3 rotate(const Quat& q, const Vec3& v) {
    return q * v;
}

Mat3 toMatrix(const Quat& q) {
    return glm::mat3_cast(q);
}

Quat quatFromMatrix(const Mat3& m) {
    return normalize(glm::quat_cast(m));
}

Quat lookRotation(const Vec3& forward, const Vec3& up) {
    const Vec3 z = glm::normalize(forward);
    const Vec3 x = glm::normalize(glm::cross(up, z));
    const Vec3 y = glm::cross(z, x);
    return quatFromMatrix(Mat3(x, y, z));
}

}  // namespace flypath
