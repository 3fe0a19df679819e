#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

#define GLM_ENABLE_EXPERIMENTAL
#include <glm/gtx/quaternion.hpp>

#include "rotation/orientation_track.h"
#include "test_support.h"

using namespace flypath;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;
using flypath::test::randomRotation;
using flypath::test::rotationDistanceDegrees;
using Side = OrientationTrack::Side;

namespace {

/// Keys that turn by a moderate random amount each step (under ~100 degrees).
OrientationKeys randomWalkKeys(std::mt19937_64& rng, std::vector<double> times) {
    std::normal_distribution<double> step(0.0, 0.6);
    OrientationKeys keys;
    keys.times = std::move(times);
    Quat q = randomRotation(rng);
    for (std::size_t i = 0; i < keys.times.size(); ++i) {
        keys.rotations.push_back(q);
        q = quatFromAxisAngle(Vec3(step(rng), step(rng), step(rng)) + Vec3(1e-3), 0.9) * q;
    }
    return keys;
}

/// Slerp as the textbook writes it, independent of the library's: the sine
/// weights sin((1-t)w)/sin(w) and sin(tw)/sin(w), w the angle between a and b
/// as 4-vectors, and no flip to the shorter arc.
Quat sineSlerp(const Quat& a, const Quat& b, double t) {
    const double cosine = std::clamp(a.w * b.w + a.x * b.x + a.y * b.y + a.z * b.z, -1.0, 1.0);
    const double w = std::acos(cosine);
    if (w < 1e-9)
        return a;
    const double wa = std::sin((1.0 - t) * w) / std::sin(w), wb = std::sin(t * w) / std::sin(w);
    return Quat(wa * a.w + wb * b.w, wa * a.x + wb * b.x, wa * a.y + wb * b.y, wa * a.z + wb * b.z);
}

const OrientationMode kQuaternionModes[] = {OrientationMode::Squad, OrientationMode::SquadTimed,
                                            OrientationMode::Slerp, OrientationMode::Nlerp};

}  // namespace

TEST_CASE("every quaternion track passes through its keys with unit norm", "[squad]") {
    std::mt19937_64 rng(2026);
    const OrientationKeys keys = randomWalkKeys(rng, {0.0, 0.7, 1.0, 2.5, 2.6, 4.0});
    for (OrientationMode mode : kQuaternionModes) {
        INFO(toString(mode));
        const auto track = makeOrientationTrack(mode, keys);
        for (std::size_t i = 0; i < keys.times.size(); ++i) {
            CHECK_THAT(rotationDistanceDegrees(track->at(keys.times[i]), keys.rotations[i]),
                       WithinAbs(0.0, 1e-9));
        }
        for (double t = -0.5; t <= 4.5; t += 0.01)
            CHECK_THAT(norm(track->at(t)), WithinAbs(1.0, 1e-12));
    }
}

TEST_CASE("SQUAD control points follow Shoemake's formula", "[squad]") {
    std::mt19937_64 rng(3);
    const OrientationKeys keys = randomWalkKeys(rng, {0, 1, 2, 3, 4});
    const std::vector<Quat> q = alignHemispheres(keys.rotations);
    const std::vector<Quat> s = squadControlPoints(q);
    REQUIRE(s.size() == q.size());
    CHECK(rotationDistanceDegrees(s.front(), q.front()) == 0.0);
    CHECK(rotationDistanceDegrees(s.back(), q.back()) == 0.0);
    std::vector<Quat> expected = q;
    for (std::size_t i = 1; i + 1 < q.size(); ++i) {
        const Quat inv = conjugate(q[i]);
        expected[i] = exp((log(q[i + 1] * inv) + log(q[i - 1] * inv)) * -0.25) * q[i];
        CHECK_THAT(rotationDistanceDegrees(s[i], expected[i]), WithinAbs(0.0, 1e-12));
    }
    // And the track is the textbook SQUAD over those points, with the slerps
    // written out here (sine weights, no shortest-arc flip).
    const auto track = makeOrientationTrack(OrientationMode::Squad, keys);
    for (double h : {0.1, 0.5, 0.93}) {
        const Quat textbook = sineSlerp(sineSlerp(q[2], q[3], h),
                                        sineSlerp(expected[2], expected[3], h), 2 * h * (1 - h));
        CHECK_THAT(rotationDistanceDegrees(track->at(2.0 + h), textbook), WithinAbs(0.0, 1e-9));
    }
}

TEST_CASE("SQUAD about one fixed axis is the closed-form angle curve", "[squad]") {
    // Rotations about one axis commute, so SQUAD reduces to arithmetic on the
    // angles: log(q(b) q(a)^-1) is the axis times (b - a)/2, so the control
    // point of key i turns by s_i = t_i - (t_(i+1) + t_(i-1) - 2 t_i)/4 (the
    // end keys are their own control points), each slerp is a linear blend of
    // angles, and squad(h) = A + 2h(1-h)(B - A) with A the blend of the keys,
    // B that of the control points.
    const Vec3 axis = glm::normalize(Vec3(1.0, 2.0, -0.5));
    const std::vector<double> angles = {0.0, 20.0, 70.0, 80.0, 140.0};  // degrees, uneven steps
    OrientationKeys keys;
    for (std::size_t i = 0; i < angles.size(); ++i) {
        keys.times.push_back(static_cast<double>(i));
        keys.rotations.push_back(quatFromAxisAngle(axis, radians(angles[i])));
    }
    std::vector<double> control = angles;
    for (std::size_t i = 1; i + 1 < angles.size(); ++i)
        control[i] = angles[i] - (angles[i + 1] + angles[i - 1] - 2.0 * angles[i]) / 4.0;
    const auto track = makeOrientationTrack(OrientationMode::Squad, keys);
    for (std::size_t i = 0; i + 1 < angles.size(); ++i) {
        for (double h : {0.0, 0.25, 0.5, 0.8}) {
            const double keyBlend = angles[i] + h * (angles[i + 1] - angles[i]);
            const double controlBlend = control[i] + h * (control[i + 1] - control[i]);
            const double angle = keyBlend + 2.0 * h * (1.0 - h) * (controlBlend - keyBlend);
            INFO("segment " << i << ", h " << h << ": " << angle << " degrees");
            CHECK_THAT(rotationDistanceDegrees(track->at(static_cast<double>(i) + h),
                                               quatFromAxisAngle(axis, radians(angle))),
                       WithinAbs(0.0, 1e-9));
        }
    }
}

TEST_CASE("SQUAD agrees with glm::intermediate + glm::squad on aligned keys", "[squad][glm]") {
    std::mt19937_64 rng(8);
    const OrientationKeys keys = randomWalkKeys(rng, {0, 1, 2, 3, 4, 5});
    const std::vector<Quat> q = alignHemispheres(keys.rotations);
    const auto track = makeOrientationTrack(OrientationMode::Squad, keys);
    for (std::size_t i = 1; i + 2 < q.size(); ++i) {
        const Quat s0 = glm::intermediate(q[i - 1], q[i], q[i + 1]);
        const Quat s1 = glm::intermediate(q[i], q[i + 1], q[i + 2]);
        for (double h = 0.05; h < 1.0; h += 0.1) {
            const Quat theirs = glm::squad(q[i], q[i + 1], s0, s1, h);
            CHECK_THAT(rotationDistanceDegrees(track->at(static_cast<double>(i) + h), theirs),
                       WithinAbs(0.0, 1e-9));
        }
    }
}

TEST_CASE("negating any key leaves every track unchanged", "[squad]") {
    std::mt19937_64 rng(4);
    const OrientationKeys keys = randomWalkKeys(rng, {0.0, 1.0, 1.5, 3.0, 3.2});
    for (OrientationMode mode : kQuaternionModes) {
        const auto reference = makeOrientationTrack(mode, keys);
        for (std::size_t flipped = 0; flipped < keys.rotations.size(); ++flipped) {
            OrientationKeys other = keys;
            other.rotations[flipped] = -other.rotations[flipped];
            const auto track = makeOrientationTrack(mode, other);
            INFO(toString(mode) << " key " << flipped);
            for (double t = 0.0; t <= 3.2; t += 0.05) {
                CHECK_THAT(rotationDistanceDegrees(track->at(t), reference->at(t)),
                           WithinAbs(0.0, 1e-9));
            }
        }
    }
}

TEST_CASE("SQUAD is C1 at interior keys with uniform spacing", "[squad]") {
    std::mt19937_64 rng(5);
    const OrientationKeys keys = randomWalkKeys(rng, {0, 1, 2, 3, 4, 5});
    const auto track = makeOrientationTrack(OrientationMode::Squad, keys);
    for (std::size_t i = 1; i + 1 < keys.times.size(); ++i) {
        const Vec3 before = track->angularVelocity(keys.times[i], Side::Before);
        const Vec3 after = track->angularVelocity(keys.times[i], Side::After);
        INFO("key " << i << " |w| " << glm::length(before));
        CHECK(glm::length(before) > 0.1);
        CHECK_THAT(glm::distance(before, after), WithinAbs(0.0, 1e-6 * glm::length(before)));
    }
    // Slerp is not: its angular velocity jumps at keys (a check that the check can fail).
    const auto piecewise = makeOrientationTrack(OrientationMode::Slerp, keys);
    const Vec3 b = piecewise->angularVelocity(2.0, Side::Before);
    const Vec3 a = piecewise->angularVelocity(2.0, Side::After);
    CHECK(glm::distance(a, b) > 0.05);
}

TEST_CASE("squad-timed keeps angular velocity continuous where SQUAD jumps by the interval ratio",
          "[squad][squad-timed]") {
    std::mt19937_64 rng(6);
    // Uneven spacing: intervals 1, 3, 0.5, 2.
    const OrientationKeys keys = randomWalkKeys(rng, {0.0, 1.0, 4.0, 4.5, 6.5});
    const auto plain = makeOrientationTrack(OrientationMode::Squad, keys);
    const auto timed = makeOrientationTrack(OrientationMode::SquadTimed, keys);
    for (std::size_t i = 1; i + 1 < keys.times.size(); ++i) {
        const double t = keys.times[i];
        const double ratio = (t - keys.times[i - 1]) / (keys.times[i + 1] - t);
        const Vec3 pb = plain->angularVelocity(t, Side::Before);
        const Vec3 pa = plain->angularVelocity(t, Side::After);
        const Vec3 tb = timed->angularVelocity(t, Side::Before);
        const Vec3 ta = timed->angularVelocity(t, Side::After);
        INFO("key " << i << ": squad speeds " << glm::length(pb) << " -> " << glm::length(pa)
                    << ", squad-timed " << glm::length(tb) << " -> " << glm::length(ta));
        // Plain SQUAD: same direction, speed scaled by t_i - t_{i-1} over t_{i+1} - t_i.
        CHECK_THAT(glm::length(pa) / glm::length(pb), WithinRel(ratio, 1e-6));
        CHECK_THAT(glm::distance(pa, pb * ratio), WithinAbs(0.0, 1e-6 * glm::length(pa)));
        // squad-timed: the whole vector is continuous.
        CHECK_THAT(glm::distance(ta, tb), WithinAbs(0.0, 1e-6 * glm::length(ta)));
    }
    // Both still pass through the keys.
    for (std::size_t i = 0; i < keys.times.size(); ++i) {
        CHECK_THAT(rotationDistanceDegrees(timed->at(keys.times[i]), keys.rotations[i]),
                   WithinAbs(0.0, 1e-9));
    }
}

TEST_CASE("squad-timed equals SQUAD when keys are evenly spaced", "[squad][squad-timed]") {
    std::mt19937_64 rng(9);
    const OrientationKeys keys = randomWalkKeys(rng, {0.0, 0.5, 1.0, 1.5, 2.0});
    const auto plain = makeOrientationTrack(OrientationMode::Squad, keys);
    const auto timed = makeOrientationTrack(OrientationMode::SquadTimed, keys);
    for (double t = 0.0; t <= 2.0; t += 0.01) {
        CHECK_THAT(rotationDistanceDegrees(plain->at(t), timed->at(t)), WithinAbs(0.0, 1e-9));
    }
}

TEST_CASE("angular velocity of slerp is constant: angle over duration", "[squad][velocity]") {
    OrientationKeys keys;
    keys.times = {1.0, 3.0};
    keys.rotations = {identityQuat(), quatFromAxisAngle(Vec3(0, 1, 0), radians(90.0))};
    const auto track = makeOrientationTrack(OrientationMode::Slerp, keys);
    for (double t : {1.0, 1.5, 2.0, 2.99, 3.0}) {
        const Vec3 w = track->angularVelocity(t);
        CHECK_THAT(w.y, WithinRel(radians(45.0), 1e-8));
        CHECK_THAT(std::abs(w.x) + std::abs(w.z), WithinAbs(0.0, 1e-9));
        CHECK_THAT(glm::length(track->angularAcceleration(t)), WithinAbs(0.0, 1e-6));
    }
}

namespace {
/// A rotation of known motion: yaw(t) = 10 t^2 degrees about +y, so the angular speed is
/// 20 t deg/s and the angular acceleration 20 deg/s^2.
class AcceleratingYaw final : public OrientationTrack {
  public:
    AcceleratingYaw() : OrientationTrack({0.0, 2.0}) {}
    Quat at(double t) const override {
        return quatFromAxisAngle(Vec3(0, 1, 0), radians(10.0 * t * t));
    }
};
}  // namespace

TEST_CASE("angular velocity and acceleration of a rotation of known motion", "[squad][velocity]") {
    const AcceleratingYaw track;
    for (double t : {0.0, 0.5, 1.0, 1.7, 2.0}) {
        INFO("t = " << t);
        const Vec3 w = track.angularVelocity(t);
        CHECK_THAT(degrees(w.y), WithinAbs(20.0 * t, 1e-6));
        CHECK_THAT(std::abs(w.x) + std::abs(w.z), WithinAbs(0.0, 1e-9));
        CHECK_THAT(degrees(track.angularAcceleration(t).y), WithinAbs(20.0, 1e-4));
    }
}

TEST_CASE("the Euler track interpolates angle triples exactly as written", "[squad][euler]") {
    EulerKeys keys;
    keys.sequence = *parseEulerSequence("YXZ");
    keys.times = {0.0, 1.0};
    keys.angles = {EulerAngles(350.0, 0.0, 0.0), EulerAngles(10.0, 0.0, 0.0)};
    const auto track = makeEulerTrack(keys);
    // Halfway the camera faces yaw 180: the long way round, as an animation package does.
    const Quat mid = track->at(0.5);
    CHECK_THAT(rotationDistanceDegrees(mid, quatFromEuler(keys.sequence, {180.0, 0.0, 0.0})),
               WithinAbs(0.0, 1e-9));
    CHECK_THAT(degrees(glm::length(track->angularVelocity(0.5))), WithinRel(340.0, 1e-6));
    // Slerp between the same keys turns 20 degrees.
    OrientationKeys q;
    q.times = keys.times;
    q.rotations = {quatFromEuler(keys.sequence, keys.angles[0]),
                   quatFromEuler(keys.sequence, keys.angles[1])};
    CHECK_THAT(
        degrees(glm::length(makeOrientationTrack(OrientationMode::Slerp, q)->angularVelocity(0.5))),
        WithinRel(20.0, 1e-6));
}

TEST_CASE("track construction rejects bad keys", "[squad]") {
    OrientationKeys keys;
    keys.times = {0.0};
    keys.rotations = {identityQuat()};
    CHECK_THROWS_AS(makeOrientationTrack(OrientationMode::Squad, keys), std::invalid_argument);
    keys.times = {0.0, 0.0};
    keys.rotations = {identityQuat(), identityQuat()};
    CHECK_THROWS_AS(makeOrientationTrack(OrientationMode::Slerp, keys), std::invalid_argument);
    keys.times = {0.0, 1.0};
    CHECK_THROWS_AS(makeOrientationTrack(OrientationMode::Euler, keys), std::invalid_argument);
}

TEST_CASE("orientation mode names", "[squad]") {
    for (OrientationMode mode : allOrientationModes()) {
        OrientationMode parsed = OrientationMode::LookAt;
        REQUIRE(parseOrientationMode(toString(mode), parsed));
        CHECK(parsed == mode);
    }
    OrientationMode m;
    CHECK_FALSE(parseOrientationMode("squadd", m));
}
