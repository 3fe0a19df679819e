#include <catch2/catch.hpp>

#include "path/pose_match.h"
#include "rotation/quaternion.h"

using namespace flypath;

namespace {

Pose poseAt(int frame, const Vec3& position, const Quat& orientation, double fov = 60.0) {
    Pose pose;
    pose.frame = frame;
    pose.position = position;
    pose.orientation = orientation;
    pose.fov = fov;
    return pose;
}

}  // namespace

TEST_CASE("samePose: poses within the tolerance are the same camera, beyond it not",
          "[pose-match]") {
    const Quat q = quatFromAxisAngle(Vec3(0, 1, 0), 0.7);
    const Pose a = poseAt(3, Vec3(2, 1, -4), q);
    CHECK(samePose(a, a));
    // The sign of a quaternion is not a different camera.
    CHECK(samePose(a, poseAt(3, a.position, -q)));
    // Turned by half the tolerance: the same; by twice it: not.
    const Quat nudge = quatFromAxisAngle(Vec3(1, 0, 0), 0.5 * kSamePoseTolerance);
    const Quat turn = quatFromAxisAngle(Vec3(1, 0, 0), 2.0 * kSamePoseTolerance);
    CHECK(samePose(a, poseAt(3, a.position, nudge * q)));
    CHECK_FALSE(samePose(a, poseAt(3, a.position, turn * q)));
    // Positions relative to their magnitude (here about 4.6 units).
    CHECK(samePose(a, poseAt(3, a.position + Vec3(2e-9, 0, 0), q)));
    CHECK_FALSE(samePose(a, poseAt(3, a.position + Vec3(1e-8, 0, 0), q)));
    CHECK_FALSE(samePose(a, poseAt(3, a.position, q, 60.0 + 1e-8)));
    CHECK(samePose(a, poseAt(3, a.position, q, 60.0 + 1e-10)));
}

TEST_CASE("shareSamePoses takes an earlier mode's pose exactly where the cameras agree",
          "[pose-match]") {
    const Quat q = quatFromAxisAngle(Vec3(0, 1, 0), 0.3);
    // Rounding-level differences, as two modes of the same curve give.
    const Quat rounded = quatFromAxisAngle(Vec3(0, 1, 0), 0.3 + 1e-15);
    const std::vector<Pose> earlier{poseAt(0, Vec3(0, 1, 0), q), poseAt(1, Vec3(1, 1, 0), q)};
    std::vector<Pose> poses{poseAt(0, Vec3(0, 1, 0), rounded),
                            poseAt(1, Vec3(1, 1, 0), quatFromAxisAngle(Vec3(0, 1, 0), 0.4))};
    REQUIRE((rounded.y != q.y || rounded.w != q.w));  // the premise: not bit-identical
    CHECK(shareSamePoses(poses, {earlier}) == 1);
    CHECK(poses[0].orientation.y == q.y);
    CHECK(poses[0].orientation.w == q.w);
    // The second camera looks elsewhere and keeps its own pose.
    CHECK(angleBetween(poses[1].orientation, q) > 0.09);
    CHECK(shareSamePoses(poses, {}) == 0);
}
