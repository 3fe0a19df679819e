// Sampling a validated path: frame counts and times, the position curves,
// arc-length reparameterization, orientation modes and the output sign rule.

#include <catch2/catch.hpp>

#include <cmath>
#include <functional>

#include "path/position_curve.h"
#include "path/sampling.h"
#include "path_test_support.h"

using namespace flypath;
using flypath::test::dump;
using flypath::test::parse;
using flypath::test::yamlLines;

namespace {

Keyframe keyAt(double time, const Vec3& position, const Quat& q = identityQuat(), double fov = 60) {
    Keyframe k;
    k.time = time;
    k.position = position;
    k.orientation = q;
    k.fov = fov;
    return k;
}

CameraPath pathOf(std::vector<Keyframe> keys, PositionMode mode = PositionMode::CatmullRom) {
    CameraPath p;
    p.keys = std::move(keys);
    p.position = mode;
    return p;
}

Quat yaw(double deg) {
    return quatFromAxisAngle(Vec3(0, 1, 0), radians(deg));
}

/// Uneven times and distances: the case where uniform formulas go wrong.
CameraPath unevenPath(PositionMode mode) {
    return pathOf(
        {keyAt(0.0, Vec3(0, 0, 0), yaw(0), 60), keyAt(0.5, Vec3(1, 0.5, 2), yaw(30), 50),
         keyAt(3.0, Vec3(6, 1, 3), yaw(80), 40), keyAt(3.5, Vec3(6.5, 1, 5), yaw(120), 45),
         keyAt(6.0, Vec3(2, 0, 9), yaw(150), 70)},
        mode);
}

/// Classic Barry-Goldman pyramid for one segment (p1 -> p2) of a centripetal curve.
Vec3 barryGoldman(const Vec3& p0, const Vec3& p1, const Vec3& p2, const Vec3& p3, double t0,
                  double t1, double t2, double t3, double t) {
    const Vec3 a1 = (t1 - t) / (t1 - t0) * p0 + (t - t0) / (t1 - t0) * p1;
    const Vec3 a2 = (t2 - t) / (t2 - t1) * p1 + (t - t1) / (t2 - t1) * p2;
    const Vec3 a3 = (t3 - t) / (t3 - t2) * p2 + (t - t2) / (t3 - t2) * p3;
    const Vec3 b1 = (t2 - t) / (t2 - t0) * a1 + (t - t0) / (t2 - t0) * a2;
    const Vec3 b2 = (t3 - t) / (t3 - t1) * a2 + (t - t1) / (t3 - t1) * a3;
    return (t2 - t) / (t2 - t1) * b1 + (t - t1) / (t2 - t1) * b2;
}

}  // namespace

TEST_CASE("frame count N = floor((t_last - t0) * fps + 1e-9) + 1 and frame times", "[sampling]") {
    CameraPath p = pathOf({keyAt(0, Vec3(0)), keyAt(5, Vec3(1, 0, 0))});
    p.fps = 24;
    CHECK(frameCount(p) == 121);
    CHECK(frameTime(p, 120) == 5.0);

    // 4.35 * 100 is 434.99999999999994 in doubles: the 1e-9 keeps the last frame.
    REQUIRE(std::floor(4.35 * 100.0) == 434.0);
    p.keys[1].time = 4.35;
    p.fps = 100;
    CHECK(frameCount(p) == 436);

    // A duration that is not a whole number of frames stops before the last key.
    p.keys[0].time = 2.0;
    p.keys[1].time = 3.01;
    p.fps = 10;
    CHECK(frameCount(p) == 11);
    CHECK(frameTime(p, 10) == Approx(3.0));

    const std::vector<Pose> poses = sampleTrack(p, OrientationMode::Squad);
    REQUIRE(poses.size() == 11);
    for (std::size_t i = 0; i < poses.size(); ++i) {
        CHECK(poses[i].frame == static_cast<int>(i));
        CHECK(poses[i].time == 2.0 + static_cast<double>(i) / 10.0);
    }
    CHECK(poses.front().position == Vec3(0));
}

TEST_CASE("every position and orientation mode passes through every key", "[sampling]") {
    CameraPath p = unevenPath(PositionMode::CatmullRom);
    // Euler keys for the euler mode, look_at targets for look-at.
    for (Keyframe& k : p.keys) {
        k.lookAt = k.position + rotate(k.orientation, Vec3(0, 0, 3));
    }
    for (PositionMode positionMode : allPositionModes()) {
        p.position = positionMode;
        for (OrientationMode mode : allOrientationModes()) {
            const PathSampler sampler(p, mode);
            for (const Keyframe& k : p.keys) {
                INFO(toString(positionMode) << " / " << toString(mode) << " at t = " << k.time);
                const Pose pose = sampler.poseAt(k.time);
                CHECK(glm::length(pose.position - k.position) < 1e-12);
                CHECK(angleBetween(pose.orientation, k.orientation) < 1e-7);
                CHECK(pose.fov == Approx(k.fov).epsilon(1e-12));
            }
        }
    }
}

TEST_CASE("catmull-rom with even keys is the uniform Catmull-Rom spline", "[sampling]") {
    const Vec3 p0(0, 0, 0), p1(1, 2, 0), p2(3, 2, 1), p3(4, 0, 5);
    const CameraPath p =
        pathOf({keyAt(0, p0, identityQuat(), 40), keyAt(1, p1, identityQuat(), 50),
                keyAt(2, p2, identityQuat(), 80), keyAt(3, p3, identityQuat(), 60)});
    const PathSampler sampler(p, OrientationMode::Slerp);
    // Uniform Catmull-Rom at the middle of segment 1: (-p0 + 9 p1 + 9 p2 - p3) / 16.
    CHECK(glm::length(sampler.poseAt(1.5).position - (-p0 + 9.0 * p1 + 9.0 * p2 - p3) / 16.0) <
          1e-12);
    // fov is interpolated like position.
    CHECK(sampler.poseAt(1.5).fov == Approx((-40 + 9 * 50 + 9 * 80 - 60) / 16.0));
}

TEST_CASE("catmull-rom and centripetal are C1 in time with uneven keys, linear is not",
          "[sampling]") {
    const double h = 1e-6;
    const auto velocityJump = [&](PositionMode mode, double t) {
        const PathSampler s(unevenPath(mode), OrientationMode::Slerp);
        const Vec3 before = (s.poseAt(t).position - s.poseAt(t - h).position) / h;
        const Vec3 after = (s.poseAt(t + h).position - s.poseAt(t).position) / h;
        return glm::length(after - before) / glm::length(after);
    };
    for (double t : {0.5, 3.0, 3.5}) {
        INFO("key at t = " << t);
        CHECK(velocityJump(PositionMode::CatmullRom, t) < 1e-4);
        CHECK(velocityJump(PositionMode::Centripetal, t) < 1e-4);
        CHECK(velocityJump(PositionMode::Linear, t) > 0.1);
    }
}

TEST_CASE("centripetal positions lie on the Barry-Goldman curve (alpha 0.5)", "[sampling]") {
    const CameraPath p = unevenPath(PositionMode::Centripetal);
    const PathSampler sampler(p, OrientationMode::Slerp);
    // Segment 1 -> 2 with its neighbours; knots from sqrt of the chord lengths.
    const Vec3 q0 = p.keys[0].position, q1 = p.keys[1].position, q2 = p.keys[2].position,
               q3 = p.keys[3].position;
    const double u0 = 0.0;
    const double u1 = u0 + std::sqrt(glm::length(q1 - q0));
    const double u2 = u1 + std::sqrt(glm::length(q2 - q1));
    const double u3 = u2 + std::sqrt(glm::length(q3 - q2));
    const auto curve = [&](double u) { return barryGoldman(q0, q1, q2, q3, u0, u1, u2, u3, u); };
    double worst = 0.0;
    double previousU = u1;
    for (int i = 1; i < 50; ++i) {
        const Vec3 sampled = sampler.poseAt(0.5 + 2.5 * i / 50.0).position;
        // Nearest point of the reference curve after the previous one (the map
        // from time to the curve parameter is monotone): golden-section search.
        double lo = previousU, hi = u2;
        const auto distance = [&](double u) { return glm::length(curve(u) - sampled); };
        double best = lo;
        for (int k = 0; k <= 400; ++k) {
            const double u = lo + (hi - lo) * k / 400.0;
            if (distance(u) < distance(best))
                best = u;
        }
        lo = std::max(previousU, best - (hi - lo) / 400.0);
        hi = std::min(u2, best + (hi - lo) / 400.0);
        for (int k = 0; k < 100; ++k) {
            const double a = lo + (hi - lo) * 0.381966;
            const double b = lo + (hi - lo) * 0.618034;
            if (distance(a) < distance(b)) {
                hi = b;
            } else {
                lo = a;
            }
        }
        CHECK(0.5 * (lo + hi) >= previousU);
        previousU = 0.5 * (lo + hi);
        worst = std::max(worst, distance(previousU));
    }
    INFO("largest distance from the reference curve: " << worst);
    CHECK(worst < 1e-9);
}

TEST_CASE("speed: constant moves at constant speed along the curve (0.1% of the length)",
          "[sampling]") {
    for (PositionMode mode : allPositionModes()) {
        INFO(toString(mode));
        CameraPath p = unevenPath(mode);
        p.speed = SpeedMode::Constant;
        const PathSampler sampler(p, OrientationMode::Squad);
        const double t0 = p.keys.front().time;
        const double t1 = p.keys.back().time;
        constexpr int kSteps = 4000;
        std::vector<double> cumulative{0.0};
        std::vector<Vec3> points{sampler.poseAt(t0).position};
        for (int i = 1; i <= kSteps; ++i) {
            points.push_back(sampler.poseAt(t0 + (t1 - t0) * i / kSteps).position);
            cumulative.push_back(cumulative.back() + glm::length(points[i] - points[i - 1]));
        }
        const double total = cumulative.back();
        // (A polyline through samples cuts linear's corners a little.)
        CHECK(total == Approx(sampler.pathLength()).epsilon(1e-4));
        double worst = 0.0;
        for (int i = 0; i <= kSteps; ++i) {
            worst = std::max(worst, std::fabs(cumulative[i] - total * i / kSteps) / total);
        }
        INFO("largest arc-length error: " << worst * 100 << "% of the path length");
        CHECK(worst < 1e-3);  // the promise
        CHECK(worst < 1e-4);  // what it achieves, as far as this polyline can tell
        // The same start and end, the same keys in the same order.
        CHECK(points.front() == p.keys.front().position);
        CHECK(glm::length(points.back() - p.keys.back().position) < 1e-12);
        const std::vector<double> keyTimes = sampler.keyTimes();
        CHECK(keyTimes.front() == t0);
        CHECK(keyTimes.back() == Approx(t1));
        for (std::size_t k = 0; k < p.keys.size(); ++k) {
            if (k > 0)
                CHECK(keyTimes[k] > keyTimes[k - 1]);
            // Orientation and fov follow the reparameterized time.
            const Pose atKey = sampler.poseAt(keyTimes[k]);
            CHECK(glm::length(atKey.position - p.keys[k].position) < 1e-9);
            CHECK(angleBetween(atKey.orientation, p.keys[k].orientation) < 1e-6);
            CHECK(atKey.fov == Approx(p.keys[k].fov).epsilon(1e-7));
        }
    }
    // The keyed version of the same path is far from constant speed, so the
    // check above can fail.
    const PathSampler keyed(unevenPath(PositionMode::CatmullRom), OrientationMode::Squad);
    const double early = glm::length(keyed.poseAt(0.26).position - keyed.poseAt(0.25).position);
    const double late = glm::length(keyed.poseAt(1.76).position - keyed.poseAt(1.75).position);
    CHECK(std::fabs(early / late - 1.0) > 0.2);
}

TEST_CASE("angular velocity: slerp turns at angle / duration, with and without constant speed",
          "[sampling]") {
    CameraPath p =
        pathOf({keyAt(0, Vec3(0), yaw(0)), keyAt(2, Vec3(4, 0, 0), yaw(90))}, PositionMode::Linear);
    const PathSampler keyed(p, OrientationMode::Slerp);
    const Vec3 w = keyed.angularVelocity(1.0);
    CHECK(w.y == Approx(radians(90) / 2.0).epsilon(1e-7));
    CHECK(std::fabs(w.x) + std::fabs(w.z) < 1e-9);
    CHECK(glm::length(keyed.angularAcceleration(1.0)) < 1e-6);

    // Uneven keys under constant speed: the chain rule agrees with differencing poses.
    CameraPath q = unevenPath(PositionMode::CatmullRom);
    q.speed = SpeedMode::Constant;
    for (OrientationMode mode : {OrientationMode::Squad, OrientationMode::Euler}) {
        const PathSampler s(q, mode);
        for (double t : {0.3, 1.7, 2.9, 4.4, 5.5}) {
            const double dt = 1e-5;
            Quat r = s.poseAt(t + dt).orientation * conjugate(s.poseAt(t - dt).orientation);
            if (r.w < 0)
                r = -r;
            const Vec3 fd = rotationVector(r) / (2 * dt);
            INFO(toString(mode) << " t = " << t);
            CHECK(glm::length(s.angularVelocity(t) - fd) < 1e-5 * std::max(1.0, glm::length(fd)));
            const Vec3 fdAcceleration =
                (s.angularVelocity(t + 1e-3) - s.angularVelocity(t - 1e-3)) / 2e-3;
            CHECK(glm::length(s.angularAcceleration(t) - fdAcceleration) <
                  1e-2 * std::max(1.0, glm::length(fdAcceleration)));
        }
    }
}

TEST_CASE("look-at aims at the interpolated target with the interpolated up", "[sampling]") {
    const PathLoadResult r = parse(yamlLines({
        "interpolation: {orientation: look-at}",
        "keys:",
        "  - time: 0",
        "    position: [0, 1, -8]",
        "    look_at: [0, 0, 0]",
        "  - time: 1",
        "    position: [8, 3, 0]",
        "    look_at: [0, 0, 0]",
        "  - time: 3",
        "    position: [0, 2, 8]",
        "    look_at: [0, 0, 0]",
        "  - time: 4",
        "    position: [-8, 1, 0]",
        "    look_at: [0, 0, 0]",
    }));
    INFO(dump(r.diagnostics));
    REQUIRE(r.diagnostics.empty());
    for (const Pose& pose : sampleTrack(r.path, OrientationMode::LookAt)) {
        const Vec3 forward = rotate(pose.orientation, Vec3(0, 0, 1));
        const Vec3 toTarget = glm::normalize(Vec3(0) - pose.position);
        CHECK(glm::length(forward - toTarget) < 1e-12);
        CHECK(std::fabs(rotate(pose.orientation, Vec3(1, 0, 0)).y) < 1e-12);  // no roll
        CHECK(rotate(pose.orientation, Vec3(0, 1, 0)).y > 0.0);
    }
    // Without look_at keys there is nothing to aim at.
    const CameraPath plain = pathOf({keyAt(0, Vec3(0)), keyAt(1, Vec3(1, 0, 0))});
    CHECK_THROWS_AS(PathSampler(plain, OrientationMode::LookAt), InputError);
}

TEST_CASE("orientation: euler interpolates the angles as written", "[sampling]") {
    const PathLoadResult r = parse(yamlLines({
        "keys:",
        "  - time: 0",
        "    position: [0, 0, 0]",
        "    euler: {order: YXZ, degrees: [350, 0, 0]}",
        "  - time: 1",
        "    position: [1, 0, 0]",
        "    euler: {order: YXZ, degrees: [10, 0, 0]}",
        "  - time: 2",
        "    position: [2, 0, 0]",
        "    axis_angle: {axis: [0, 1, 0], degrees: 40}",
    }));
    REQUIRE(!hasErrors(r.diagnostics));
    // Written keys as written; the axis_angle key unwrapped next to the previous.
    const std::vector<EulerAngles> angles = eulerKeyAngles(r.path);
    CHECK(angles[0] == EulerAngles(350, 0, 0));
    CHECK(angles[1] == EulerAngles(10, 0, 0));
    CHECK(glm::length(angles[2] - EulerAngles(40, 0, 0)) < 1e-9);

    // Halfway from 350 to 10: euler sweeps through yaw 180 (looking back along -z),
    // slerp takes the short way through yaw 0 (+z).
    const Vec3 eulerForward =
        rotate(PathSampler(r.path, OrientationMode::Euler).poseAt(0.5).orientation, Vec3(0, 0, 1));
    const Vec3 slerpForward =
        rotate(PathSampler(r.path, OrientationMode::Slerp).poseAt(0.5).orientation, Vec3(0, 0, 1));
    CHECK(glm::length(eulerForward - Vec3(0, 0, -1)) < 1e-9);
    CHECK(glm::length(slerpForward - Vec3(0, 0, 1)) < 1e-9);

    // A quaternion key after an Euler key: the triple nearest the previous one.
    CameraPath p = r.path;
    p.keys[2].orientation = yaw(-20);
    p.keys[1].eulerDegrees = EulerAngles(370, 0, 0);
    CHECK(glm::length(eulerKeyAngles(p)[2] - EulerAngles(340, 0, 0)) < 1e-9);
}

TEST_CASE("sampleTrack signs: frame 0 has w >= 0, each frame in the previous one's hemisphere",
          "[sampling]") {
    // Turning 300 degrees in all: the continuous track passes w < 0.
    CameraPath p = pathOf({keyAt(0, Vec3(0), yaw(0)), keyAt(1, Vec3(1, 0, 0), yaw(100)),
                           keyAt(2, Vec3(2, 0, 0), yaw(200)), keyAt(3, Vec3(3, 0, 0), yaw(300))});
    p.keys[0].orientation = -p.keys[0].orientation;  // written with w < 0
    for (OrientationMode mode : {OrientationMode::Squad, OrientationMode::Slerp,
                                 OrientationMode::Nlerp, OrientationMode::SquadTimed}) {
        const std::vector<Pose> poses = sampleTrack(p, mode);
        CHECK(poses.front().orientation.w >= 0.0);
        bool sawNegativeW = false;
        for (std::size_t i = 1; i < poses.size(); ++i) {
            CHECK(dot(poses[i - 1].orientation, poses[i].orientation) >= 0.0);
            sawNegativeW = sawNegativeW || poses[i].orientation.w < 0.0;
        }
        CHECK(sawNegativeW);
    }
    // w == 0 at frame 0: the first non-zero component decides.
    std::vector<Pose> half(1);
    half[0].orientation = Quat(0.0, 0.0, -1.0, 0.0);
    alignOutputSigns(half);
    CHECK(half[0].orientation.y == 1.0);
}

TEST_CASE("position curves expose one-sided derivatives consistent with values", "[sampling]") {
    const PathCurves curves(unevenPath(PositionMode::Centripetal));
    for (double t : {0.1, 1.0, 3.2, 5.9}) {
        const double h = 1e-6;
        const Vec3 fd = (curves.position(t + h) - curves.position(t - h)) / (2 * h);
        CHECK(glm::length(curves.velocity(t) - fd) < 1e-6 * glm::length(fd));
    }
}
