#include <catch2/catch.hpp>

#include "rotation/quaternion.h"
#include "test_support.h"

using namespace flypath;
using Catch::Matchers::WithinAbs;
using flypath::test::randomRotation;
using flypath::test::readCsv;
using flypath::test::rotationDistanceDegrees;

TEST_CASE("log and exp are inverse", "[rotation][quaternion]") {
    std::mt19937_64 rng(20261213);
    std::uniform_real_distribution<double> coord(-1.5, 1.5);
    for (int n = 0; n < 200; ++n) {
        // Pure quaternions with |v| < pi/2 map one to one onto unit quaternions with w > 0.
        const Vec3 v(coord(rng), coord(rng), coord(rng));
        if (glm::length(v) >= kPi / 2.0)
            continue;
        const Quat l = log(exp(Quat(0.0, v.x, v.y, v.z)));
        CHECK_THAT(l.w, WithinAbs(0.0, 1e-14));
        CHECK_THAT(l.x, WithinAbs(v.x, 1e-12));
        CHECK_THAT(l.y, WithinAbs(v.y, 1e-12));
        CHECK_THAT(l.z, WithinAbs(v.z, 1e-12));
    }
    // exp keeps the real part (GLM's does not, upstream #988).
    const Quat e = exp(Quat(1.0, 0.0, 0.0, 0.0));
    CHECK_THAT(e.w, WithinAbs(std::exp(1.0), 1e-14));
    // And near zero the series branch is continuous with the direct formula.
    const Quat tiny = log(exp(Quat(0.0, 1e-9, -2e-9, 3e-9)));
    CHECK_THAT(tiny.x, WithinAbs(1e-9, 1e-22));
    CHECK_THAT(tiny.z, WithinAbs(3e-9, 1e-22));
}

TEST_CASE("pow interpolates the rotation angle", "[rotation][quaternion]") {
    const Quat q = quatFromAxisAngle(Vec3(0, 1, 0), radians(90.0));
    CHECK_THAT(
        rotationDistanceDegrees(pow(q, 0.5), quatFromAxisAngle(Vec3(0, 1, 0), radians(45.0))),
        WithinAbs(0.0, 1e-9));
    CHECK_THAT(rotationDistanceDegrees(pow(q, 2.0), quatFromAxisAngle(Vec3(0, 1, 0), kPi)),
               WithinAbs(0.0, 1e-9));
    CHECK_THAT(norm(pow(q, 0.3)), WithinAbs(1.0, 1e-15));
}

TEST_CASE("inverse and conjugate undo a rotation", "[rotation][quaternion]") {
    std::mt19937_64 rng(7);
    for (int n = 0; n < 50; ++n) {
        const Quat q = randomRotation(rng);
        const Quat i = q * inverse(q);
        CHECK_THAT(i.w, WithinAbs(1.0, 1e-14));
        CHECK_THAT(rotationDistanceDegrees(inverse(q), conjugate(q)), WithinAbs(0.0, 1e-9));
    }
}

TEST_CASE("slerp endpoints, midpoint and unit norm", "[rotation][slerp]") {
    std::mt19937_64 rng(42);
    for (int n = 0; n < 100; ++n) {
        const Quat a = randomRotation(rng), b = randomRotation(rng);
        CHECK_THAT(rotationDistanceDegrees(slerp(a, b, 0.0), a), WithinAbs(0.0, 1e-6));
        CHECK_THAT(rotationDistanceDegrees(slerp(a, b, 1.0), b), WithinAbs(0.0, 1e-6));
        const Quat mid = slerp(a, b, 0.5);
        CHECK_THAT(angleBetween(a, mid), WithinAbs(angleBetween(mid, b), 1e-9));
        CHECK_THAT(angleBetween(a, mid) * 2.0, WithinAbs(angleBetween(a, b), 1e-9));
        for (double t : {0.1, 0.37, 0.81})
            CHECK_THAT(norm(slerp(a, b, t)), WithinAbs(1.0, 1e-14));
    }
}

TEST_CASE("slerp moves at constant angular speed along the shorter arc", "[rotation][slerp]") {
    std::mt19937_64 rng(99);
    for (int n = 0; n < 20; ++n) {
        const Quat a = randomRotation(rng);
        const Quat b = -randomRotation(rng);  // sign must not matter
        const double total = angleBetween(a, b);
        REQUIRE(total <= kPi + 1e-12);
        for (int k = 1; k <= 10; ++k) {
            const double t = k / 10.0;
            CHECK_THAT(angleBetween(a, slerp(a, b, t)), WithinAbs(t * total, 1e-9));
        }
    }
}

TEST_CASE("slerp is smooth where it switches to the small-angle series", "[rotation][slerp]") {
    // Rotations a tiny angle apart: slerp must still be exact to rounding, and the result
    // must move monotonically and linearly in t across the switching angle.
    const Quat a = quatFromAxisAngle(Vec3(1, 2, 3), 0.7);
    for (double angle : {1e-3, 2.0000001e-6, 1.9999999e-6, 1e-9, 1e-13}) {
        const Quat b = quatFromAxisAngle(Vec3(0.3, -1, 0.2), angle) * a;
        for (double t : {0.25, 0.5, 0.75}) {
            const Quat s = slerp(a, b, t);
            CHECK_THAT(angleBetween(a, s), WithinAbs(t * angle, 1e-15 + 1e-7 * angle));
            CHECK_THAT(norm(s), WithinAbs(1.0, 1e-15));
        }
    }
    // Identical inputs give the input back.
    CHECK_THAT(rotationDistanceDegrees(slerp(a, a, 0.3), a), WithinAbs(0.0, 1e-12));
}

TEST_CASE("slerp of antipodal quaternions returns the same rotation", "[rotation][slerp]") {
    // q and -q are the same rotation: the shortest arc is no motion at all.
    const Quat a = quatFromAxisAngle(Vec3(0, 0, 1), 0.4);
    for (double t : {0.0, 0.5, 1.0})
        CHECK_THAT(rotationDistanceDegrees(slerp(a, -a, t), a), WithinAbs(0.0, 1e-9));
    // Without the flip the arc is undefined; the documented answer is still unit.
    CHECK_THAT(norm(slerpNoFlip(a, -a, 0.5)), WithinAbs(1.0, 1e-14));
    CHECK_THAT(rotationDistanceDegrees(slerpNoFlip(a, -a, 0.0), a), WithinAbs(0.0, 1e-9));
}

TEST_CASE("slerp agrees with scipy's reference vectors", "[rotation][slerp]") {
    const auto rows = readCsv(FLYPATH_TEST_DATA_DIR "/slerp-scipy.csv");
    REQUIRE(rows.size() >= 10);
    for (const auto& r : rows) {
        REQUIRE(r.size() == 13);
        auto num = [&](int i) { return std::stod(r[static_cast<std::size_t>(i)]); };
        const Quat q0(num(0), num(1), num(2), num(3));
        const Quat q1(num(4), num(5), num(6), num(7));
        const Quat expected(num(9), num(10), num(11), num(12));
        CHECK_THAT(rotationDistanceDegrees(slerp(q0, q1, num(8)), expected), WithinAbs(0.0, 1e-6));
    }
}

TEST_CASE("nlerp stays unit, takes the shorter arc and hits the endpoints", "[rotation][nlerp]") {
    std::mt19937_64 rng(5);
    for (int n = 0; n < 50; ++n) {
        const Quat a = randomRotation(rng), b = randomRotation(rng);
        CHECK_THAT(norm(nlerp(a, b, 0.4)), WithinAbs(1.0, 1e-14));
        CHECK_THAT(rotationDistanceDegrees(nlerp(a, b, 1.0), b), WithinAbs(0.0, 1e-6));
        // Midpoints of nlerp and slerp coincide (symmetry).
        CHECK_THAT(rotationDistanceDegrees(nlerp(a, b, 0.5), slerp(a, b, 0.5)),
                   WithinAbs(0.0, 1e-6));
    }
}

TEST_CASE("toMatrix columns are the images of the local axes", "[rotation][quaternion]") {
    const Quat q = quatFromAxisAngle(Vec3(0, 1, 0), radians(90.0));
    const Mat3 m = toMatrix(q);
    // A yaw of +90 about +y turns the camera's forward (+z) to +x (POV-Ray's rotate y*90).
    CHECK_THAT(m[2].x, WithinAbs(1.0, 1e-15));
    CHECK_THAT(m[2].z, WithinAbs(0.0, 1e-15));
    const Vec3 f = rotate(q, Vec3(0, 0, 1));
    CHECK_THAT(f.x, WithinAbs(1.0, 1e-15));
    std::mt19937_64 rng(11);
    for (int n = 0; n < 20; ++n) {
        const Quat r = randomRotation(rng);
        CHECK_THAT(rotationDistanceDegrees(quatFromMatrix(toMatrix(r)), r), WithinAbs(0.0, 1e-7));
    }
}

TEST_CASE("lookRotation aims local +z at the target with +y up", "[rotation][quaternion]") {
    CHECK_THAT(rotationDistanceDegrees(lookRotation(Vec3(0, 0, 1), Vec3(0, 1, 0)), identityQuat()),
               WithinAbs(0.0, 1e-9));
    const Vec3 forward = glm::normalize(Vec3(1, -0.5, 2));
    const Quat q = lookRotation(forward, Vec3(0, 1, 0));
    const Vec3 z = rotate(q, Vec3(0, 0, 1)), y = rotate(q, Vec3(0, 1, 0)),
               x = rotate(q, Vec3(1, 0, 0));
    CHECK_THAT(glm::distance(z, forward), WithinAbs(0.0, 1e-12));
    CHECK_THAT(x.y, WithinAbs(0.0, 1e-12));  // no roll: right stays horizontal
    CHECK(y.y > 0.0);
}

TEST_CASE("rotationVector and quatFromAxisAngle round trip", "[rotation][quaternion]") {
    const Vec3 v(0.3, -0.2, 1.1);
    const Vec3 back = rotationVector(quatFromAxisAngle(v, glm::length(v)));
    CHECK_THAT(glm::distance(back, v), WithinAbs(0.0, 1e-12));
    CHECK_THAT(glm::length(rotationVector(-quatFromAxisAngle(v, glm::length(v)))),
               WithinAbs(glm::length(v), 1e-12));
}
