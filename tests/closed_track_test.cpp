// Closed tracks: the seam (last key = first key) is as smooth as any interior key.

#include <catch2/catch.hpp>

#include <random>

#include "rotation/orientation_track.h"
#include "rotation/rotation_spline.h"
#include "rotation/squad_control_points.h"
#include "test_support.h"

using namespace flypath;
using flypath::test::rotationDistanceDegrees;
using Side = OrientationTrack::Side;

namespace {

/// A loop: random keys at uneven times, the last key the first again (with its sign
/// flipped, which must not matter).
OrientationKeys loopKeys(std::uint64_t seed, std::size_t count) {
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    std::uniform_real_distribution<double> interval(0.3, 1.5);
    OrientationKeys keys;
    double t = 0.0;
    Quat q = flypath::test::randomRotation(rng);
    for (std::size_t i = 0; i + 1 < count; ++i) {
        keys.times.push_back(t);
        keys.rotations.push_back(q);
        t += interval(rng);
        q = quatFromAxisAngle(Vec3(unit(rng), unit(rng), unit(rng)) + Vec3(1e-3),
                              0.4 + 0.6 * std::abs(unit(rng))) *
            q;
    }
    keys.times.push_back(t);
    keys.rotations.push_back(-keys.rotations.front());
    return keys;
}

std::unique_ptr<OrientationTrack> build(const std::string& name, const OrientationKeys& keys,
                                        TrackEnds ends) {
    if (name == "spline")
        return makeSplineTrack(keys, ends);
    if (name == "tcb") {
        std::vector<TcbParameters> p(keys.times.size(), TcbParameters{0.2, 0.0, -0.3});
        return makeTcbTrack(keys, p, ends);
    }
    OrientationMode mode = OrientationMode::Squad;
    REQUIRE(parseOrientationMode(name, mode));
    return makeOrientationTrack(mode, keys, ends);
}

double relativeGap(const Vec3& a, const Vec3& b) {
    return glm::distance(a, b) / std::max(glm::length(a), glm::length(b));
}

}  // namespace

TEST_CASE("closed tracks turn at the same rate on both sides of the seam", "[closed]") {
    for (std::size_t count : {4u, 5u, 7u}) {
        const OrientationKeys keys = loopKeys(40 + count, count);
        const double t0 = keys.times.front(), t1 = keys.times.back();
        for (const char* name : {"squad", "squad-timed", "tcb", "spline"}) {
            INFO(name << ", " << count << " keys");
            const auto closed = build(name, keys, TrackEnds::Closed);
            const auto open = build(name, keys, TrackEnds::Open);
            for (std::size_t i = 0; i < keys.times.size(); ++i)
                CHECK(rotationDistanceDegrees(closed->at(keys.times[i]), keys.rotations[i]) < 1e-9);
            const Vec3 leaving = closed->angularVelocity(t0, Side::After);
            const Vec3 arriving = closed->angularVelocity(t1, Side::Before);
            CHECK(glm::length(leaving) > 0.01);
            // squad's rate jumps by the interval ratio at any key, the seam included; the
            // others are C1 there.
            if (std::string(name) != "squad")
                CHECK(relativeGap(leaving, arriving) < 1e-6);
            else
                CHECK(glm::dot(leaving, arriving) > 0.0);
            // Open, the same keys stop being smooth at the seam (so the check can fail).
            CHECK(relativeGap(open->angularVelocity(t0, Side::After),
                              open->angularVelocity(t1, Side::Before)) > 1e-2);
            if (std::string(name) == "spline") {
                const Vec3 a0 = closed->angularAcceleration(t0, Side::After);
                const Vec3 a1 = closed->angularAcceleration(t1, Side::Before);
                INFO("acceleration " << glm::length(a0) << " vs " << glm::length(a1));
                CHECK(relativeGap(a0, a1) < 1e-3);
            }
        }
    }
}

TEST_CASE("closed squad with even spacing is C1 at the seam as at any key", "[closed]") {
    OrientationKeys keys = loopKeys(9, 6);
    for (std::size_t i = 0; i < keys.times.size(); ++i)
        keys.times[i] = static_cast<double>(i);
    const auto track = makeOrientationTrack(OrientationMode::Squad, keys, TrackEnds::Closed);
    CHECK(relativeGap(track->angularVelocity(0.0, Side::After),
                      track->angularVelocity(5.0, Side::Before)) < 1e-6);
}
