// `tcb`: Kochanek-Bartels tangents for quaternions (and the weights positions share).

#include <catch2/catch.hpp>

#include <random>

#include "rotation/orientation_track.h"
#include "rotation/squad_control_points.h"
#include "test_support.h"

using namespace flypath;
using Catch::Matchers::WithinAbs;
using flypath::test::rotationDistanceDegrees;
using Side = OrientationTrack::Side;

namespace {

OrientationKeys walk(std::uint64_t seed, std::vector<double> times) {
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    OrientationKeys keys;
    keys.times = std::move(times);
    Quat q = flypath::test::randomRotation(rng);
    for (std::size_t i = 0; i < keys.times.size(); ++i) {
        keys.rotations.push_back(q);
        q = quatFromAxisAngle(Vec3(unit(rng), unit(rng), unit(rng)) + Vec3(1e-3),
                              0.3 + std::abs(unit(rng))) *
            q;
    }
    return keys;
}

/// The rotation vector from a to b in world axes.
Vec3 chord(const Quat& a, const Quat& b) {
    return rotationVector(b * conjugate(a));
}

bool close(const Vec3& a, const Vec3& b, double relative) {
    return glm::distance(a, b) <= relative * std::max(glm::length(a), glm::length(b));
}

}  // namespace

TEST_CASE("tcb with zero parameters is squad for even spacing", "[tcb]") {
    const OrientationKeys keys = walk(11, {0.0, 0.5, 1.0, 1.5, 2.0, 2.5});
    const auto tcb = makeTcbTrack(keys, {});
    const auto squad = makeOrientationTrack(OrientationMode::Squad, keys);
    for (double t = 0.0; t <= 2.5; t += 0.01)
        CHECK(rotationDistanceDegrees(tcb->at(t), squad->at(t)) < 1e-9);
}

TEST_CASE("tcb with zero parameters and uneven spacing turns at the chord over both intervals",
          "[tcb]") {
    const OrientationKeys keys = walk(12, {0.0, 0.3, 1.5, 1.9, 3.0});
    const auto tcb = makeTcbTrack(keys, {});
    const auto timed = makeOrientationTrack(OrientationMode::SquadTimed, keys);
    const auto& q = keys.rotations;
    for (std::size_t i = 1; i + 1 < q.size(); ++i) {
        const double ti = keys.times[i];
        INFO("key " << i);
        const Vec3 expected = (chord(q[i - 1], q[i]) + chord(q[i], q[i + 1])) /
                              (keys.times[i + 1] - keys.times[i - 1]);
        const Vec3 before = tcb->angularVelocity(ti, Side::Before);
        const Vec3 after = tcb->angularVelocity(ti, Side::After);
        CHECK(close(before, expected, 1e-6));
        CHECK(close(after, expected, 1e-6));
        // Not squad-timed's Bessel weighting (the intervals differ by 4x and 3x here).
        CHECK_FALSE(close(timed->angularVelocity(ti, Side::After), expected, 1e-2));
    }
}

TEST_CASE(
    "tcb: tension 1 stops at the key, continuity -1 is a corner, bias 1 follows the "
    "arriving chord",
    "[tcb]") {
    const OrientationKeys keys = walk(13, {0.0, 1.0, 2.0, 3.0});
    const auto& q = keys.rotations;
    const Vec3 arriving = chord(q[0], q[1]);  // per second: the intervals are 1 s
    const Vec3 leaving = chord(q[1], q[2]);
    std::vector<TcbParameters> p(4);

    p[1] = {1.0, 0.0, 0.0};
    auto track = makeTcbTrack(keys, p);
    CHECK(glm::length(track->angularVelocity(1.0, Side::Before)) < 1e-6);
    CHECK(glm::length(track->angularVelocity(1.0, Side::After)) < 1e-6);

    p[1] = {0.0, -1.0, 0.0};
    track = makeTcbTrack(keys, p);
    CHECK(close(track->angularVelocity(1.0, Side::Before), arriving, 1e-6));
    CHECK(close(track->angularVelocity(1.0, Side::After), leaving, 1e-6));

    p[1] = {0.0, 0.0, 1.0};
    track = makeTcbTrack(keys, p);
    CHECK(close(track->angularVelocity(1.0, Side::Before), arriving, 1e-6));
    CHECK(close(track->angularVelocity(1.0, Side::After), arriving, 1e-6));

    p[1] = {0.0, 0.0, -1.0};
    track = makeTcbTrack(keys, p);
    CHECK(close(track->angularVelocity(1.0, Side::Before), leaving, 1e-6));
    CHECK(close(track->angularVelocity(1.0, Side::After), leaving, 1e-6));

    // Still through every key.
    for (std::size_t i = 0; i < q.size(); ++i)
        CHECK(rotationDistanceDegrees(track->at(keys.times[i]), q[i]) < 1e-9);
    CHECK_THROWS_AS(makeTcbTrack(keys, std::vector<TcbParameters>(3)), std::invalid_argument);
}
