// The frame changes of blender/camera_frames.h, checked against their definitions:
// the same world point must land on the same spot of the picture in either frame.

#include <cmath>
#include <random>

#include <catch2/catch.hpp>

#include "blender/camera_frames.h"
#include "rotation/euler.h"
#include "test_support.h"

using namespace flypath;
using namespace flypath::blender;
using flypath::test::randomRotation;
using flypath::test::rotationDistanceDegrees;

namespace {

const Mat3 kSwapYZ(1, 0, 0, 0, 0, 1, 0, 1, 0);

double maxDifference(const Mat3& a, const Mat3& b) {
    double worst = 0.0;
    for (int c = 0; c < 3; ++c)
        for (int r = 0; r < 3; ++r)
            worst = std::max(worst, std::abs(a[c][r] - b[c][r]));
    return worst;
}

double maxDifference(const Vec3& a, const Vec3& b) {
    return std::max({std::abs(a.x - b.x), std::abs(a.y - b.y), std::abs(a.z - b.z)});
}

// Where a world point lands on the picture plane at distance 1, (right, up) in
// units of that distance; each renderer's own convention: POV-Ray's camera
// looks along local +z, Blender's and glTF's along local -Z.
glm::dvec2 povImagePoint(const Vec3& world, const Vec3& eye, const Mat3& rotation) {
    const Vec3 local = glm::transpose(rotation) * (world - eye);
    return {local.x / local.z, local.y / local.z};
}
glm::dvec2 minusZImagePoint(const Vec3& world, const Vec3& eye, const Mat3& rotation) {
    const Vec3 local = glm::transpose(rotation) * (world - eye);
    return {local.x / -local.z, local.y / -local.z};
}

}  // namespace

TEST_CASE("the identity pose becomes a Blender camera looking along +Y with +Z up", "[blender]") {
    const Mat3 r = toBlenderRotation(Mat3(1.0));
    CHECK(maxDifference(-r[2], Vec3(0, 1, 0)) < 1e-15);  // forward: local -Z
    CHECK(maxDifference(r[1], Vec3(0, 0, 1)) < 1e-15);   // up: local +Y
    CHECK(maxDifference(r[0], Vec3(1, 0, 0)) < 1e-15);   // right: local +X
    // Blender shows this camera as rotation_euler (90, 0, 0).
    const Quat q = toBlenderQuat(identityQuat());
    CHECK(rotationDistanceDegrees(q, quatFromAxisAngle(Vec3(1, 0, 0), radians(90.0))) < 1e-12);
}

TEST_CASE("points swap y and z, and the maps are their own inverses", "[blender]") {
    CHECK(toBlenderPoint(Vec3(1, 2, 3)) == Vec3(1, 3, 2));
    CHECK(fromBlenderPoint(Vec3(1, 3, 2)) == Vec3(1, 2, 3));
    CHECK(toYUpPoint(Vec3(1, 2, 3)) == Vec3(1, 2, -3));
    CHECK(fromYUpPoint(Vec3(1, 2, -3)) == Vec3(1, 2, 3));
    std::mt19937_64 rng(1313);
    for (int i = 0; i < 200; ++i) {
        const Quat q = randomRotation(rng);
        const Mat3 m = toMatrix(q);
        CHECK(maxDifference(fromBlenderRotation(toBlenderRotation(m)), m) < 1e-15);
        const Quat back = fromBlenderQuat(toBlenderQuat(q));
        CHECK(std::abs(back.w - q.w) + std::abs(back.x - q.x) + std::abs(back.y - q.y) +
                  std::abs(back.z - q.z) <
              1e-15);
        CHECK(rotationDistanceDegrees(fromYUpQuat(toYUpQuat(q)), q) < 1e-12);
    }
}

TEST_CASE("the quaternion formulas are the matrix maps, as proper rotations", "[blender]") {
    std::mt19937_64 rng(2026);
    for (int i = 0; i < 500; ++i) {
        const Quat q = randomRotation(rng);
        const Mat3 rb = toBlenderRotation(toMatrix(q));
        CHECK(std::abs(glm::determinant(rb) - 1.0) < 1e-14);
        CHECK(maxDifference(toMatrix(toBlenderQuat(q)), rb) < 1e-14);
        CHECK(std::abs(norm(toBlenderQuat(q)) - 1.0) < 1e-15);
        const Mat3 ry = toYUpRotation(toMatrix(q));
        CHECK(std::abs(glm::determinant(ry) - 1.0) < 1e-14);
        CHECK(maxDifference(toMatrix(toYUpQuat(q)), ry) < 1e-14);
    }
}

TEST_CASE("a world point lands on the same spot of the picture in every frame", "[blender]") {
    std::mt19937_64 rng(77);
    std::uniform_real_distribution<double> coordinate(-10.0, 10.0);
    int checked = 0;
    for (int i = 0; i < 500; ++i) {
        const Quat q = randomRotation(rng);
        const Vec3 eye(coordinate(rng), coordinate(rng), coordinate(rng));
        const Vec3 world(coordinate(rng), coordinate(rng), coordinate(rng));
        const Mat3 rp = toMatrix(q);
        if ((glm::transpose(rp) * (world - eye)).z < 0.1)
            continue;  // behind the camera
        ++checked;
        const glm::dvec2 pov = povImagePoint(world, eye, rp);
        const glm::dvec2 b = minusZImagePoint(toBlenderPoint(world), toBlenderPoint(eye),
                                              toMatrix(toBlenderQuat(q)));
        const glm::dvec2 y =
            minusZImagePoint(toYUpPoint(world), toYUpPoint(eye), toMatrix(toYUpQuat(q)));
        CHECK(std::abs(b.x - pov.x) + std::abs(b.y - pov.y) < 1e-9 * (1 + std::abs(pov.x)));
        CHECK(std::abs(y.x - pov.x) + std::abs(y.y - pov.y) < 1e-9 * (1 + std::abs(pov.x)));
    }
    CHECK(checked > 100);
}

TEST_CASE("a swapped or mirrored axis would move points on the picture", "[blender]") {
    // What the test above guards against: mapping points by M but forgetting S (or
    // using S alone) mirrors the picture or turns the camera round.
    const Quat q = quatFromAxisAngle(Vec3(0.3, 1, 0.2), 0.7);
    const Vec3 eye(1, 2, -5), world(2, 2.5, 3);
    const glm::dvec2 pov = povImagePoint(world, eye, toMatrix(q));
    const Mat3 withoutS = kSwapYZ * toMatrix(q);  // determinant -1: a mirror
    CHECK(glm::determinant(withoutS) < 0);
    const glm::dvec2 mirrored =
        minusZImagePoint(toBlenderPoint(world), toBlenderPoint(eye), withoutS);
    CHECK(std::abs(mirrored.x - pov.x) + std::abs(mirrored.y - pov.y) > 0.1);
}

TEST_CASE("lens and field of view with sensor_fit HORIZONTAL", "[blender]") {
    CHECK(lensFromFov(90.0) == Approx(18.0).epsilon(1e-14));
    // Blender's default camera: 50 mm on a 36 mm sensor.
    CHECK(fovFromLens(50.0) == Approx(39.597752709049864).epsilon(1e-13));
    for (double fov : {0.5, 10.0, 60.0, 120.0, 179.0})
        CHECK(fovFromLens(lensFromFov(fov)) == Approx(fov).epsilon(1e-13));
    CHECK(verticalFov(90.0, 320, 240) == Approx(degrees(2 * std::atan(0.75))).epsilon(1e-14));
    CHECK(horizontalFov(verticalFov(67.0, 640, 360), 640, 360) == Approx(67.0).epsilon(1e-13));
}

TEST_CASE("Blender XYZ Euler angles are flypath's intrinsic YZX [-c, -b, 90 - a]", "[blender]") {
    const EulerSequence blenderXYZ = *parseEulerSequence("xyz");  // R = Rz(c) Ry(b) Rx(a)
    CHECK(blenderEulerXYZOrder() == *parseEulerSequence("YZX"));
    std::mt19937_64 rng(9);
    std::uniform_real_distribution<double> angle(-400.0, 400.0);
    for (int i = 0; i < 300; ++i) {
        const EulerAngles abc(angle(rng), angle(rng), angle(rng));
        const Mat3 pov = fromBlenderRotation(toMatrix(quatFromEuler(blenderXYZ, abc)));
        const Quat flypathKey = quatFromEuler(blenderEulerXYZOrder(), fromBlenderEulerXYZ(abc));
        CHECK(maxDifference(toMatrix(flypathKey), pov) < 1e-13);
    }
}

TEST_CASE("a pose goes to Blender and back", "[blender]") {
    Pose pose;
    pose.frame = 12;
    pose.position = Vec3(1.5, -2, 7);
    pose.orientation = normalize(Quat(0.9, 0.1, -0.3, 0.2));
    pose.fov = 47.5;
    const BlenderPose b = toBlenderPose(pose);
    CHECK(b.frame == 12);
    CHECK(b.location == Vec3(1.5, 7, -2));
    CHECK(b.lens == Approx(18.0 / std::tan(radians(47.5) / 2)).epsilon(1e-14));
    const Pose back = fromBlenderPose(b);
    CHECK(maxDifference(back.position, pose.position) == 0.0);
    CHECK(rotationDistanceDegrees(back.orientation, pose.orientation) < 1e-12);
    CHECK(back.fov == Approx(47.5).epsilon(1e-14));
}
