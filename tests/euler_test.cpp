#include <catch2/catch.hpp>

#include "rotation/euler.h"
#include "test_support.h"

using namespace flypath;
using Catch::Matchers::WithinAbs;
using flypath::test::randomRotation;
using flypath::test::readCsv;
using flypath::test::rotationDistanceDegrees;

TEST_CASE("24 Euler sequences named as scipy names them", "[euler]") {
    const auto& all = allEulerSequences();
    REQUIRE(all.size() == 24);
    CHECK(all.front().name() == "XYZ");
    CHECK(all[2].name() == "YXZ");
    CHECK(all[11].name() == "ZYZ");
    CHECK(all[12].name() == "xyz");
    CHECK(all[23].name() == "zyz");
    for (const EulerSequence& seq : all) {
        const auto parsed = parseEulerSequence(seq.name());
        REQUIRE(parsed);
        CHECK(*parsed == seq);
    }
    CHECK_FALSE(parseEulerSequence("XXY"));
    CHECK_FALSE(parseEulerSequence("Xyz"));
    CHECK_FALSE(parseEulerSequence("yxzx"));
}

TEST_CASE("quatFromEuler matches scipy for all 24 conventions", "[euler]") {
    const auto rows = readCsv(FLYPATH_TEST_DATA_DIR "/euler-scipy.csv");
    REQUIRE(rows.size() == 96);
    int perSequence[24] = {};
    for (const auto& r : rows) {
        REQUIRE(r.size() == 8);
        const auto seq = parseEulerSequence(r[0]);
        REQUIRE(seq);
        const EulerAngles angles(std::stod(r[1]), std::stod(r[2]), std::stod(r[3]));
        const Quat expected(std::stod(r[4]), std::stod(r[5]), std::stod(r[6]), std::stod(r[7]));
        INFO(r[0] << " " << r[1] << "," << r[2] << "," << r[3]);
        CHECK_THAT(rotationDistanceDegrees(quatFromEuler(*seq, angles), expected),
                   WithinAbs(0.0, 1e-9));
        // And back: the triple found reproduces scipy's rotation.
        CHECK_THAT(
            rotationDistanceDegrees(quatFromEuler(*seq, eulerFromQuat(*seq, expected)), expected),
            WithinAbs(0.0, 1e-9));
        for (std::size_t i = 0; i < 24; ++i)
            perSequence[i] += allEulerSequences()[i] == *seq;
    }
    for (int count : perSequence)
        CHECK(count == 4);
}

TEST_CASE("extrinsic xyz equals POV-Ray's rotate <a, b, c>", "[euler][pov]") {
    // POV-Ray rotates about x, then y, then z, world axes. Worked out by hand:
    const EulerSequence xyz = *parseEulerSequence("xyz");
    // rotate <0, 90, 0> turns the forward axis +z to +x.
    Vec3 f = rotate(quatFromEuler(xyz, {0, 90, 0}), Vec3(0, 0, 1));
    CHECK_THAT(glm::distance(f, Vec3(1, 0, 0)), WithinAbs(0.0, 1e-12));
    // rotate <90, 0, 0> tilts +z down to -y (POV-Ray's left-handed rotation about x).
    f = rotate(quatFromEuler(xyz, {90, 0, 0}), Vec3(0, 0, 1));
    CHECK_THAT(glm::distance(f, Vec3(0, -1, 0)), WithinAbs(0.0, 1e-12));
    // rotate <0, 0, 90> turns +x to +y.
    f = rotate(quatFromEuler(xyz, {0, 0, 90}), Vec3(1, 0, 0));
    CHECK_THAT(glm::distance(f, Vec3(0, 1, 0)), WithinAbs(0.0, 1e-12));
    // rotate <30, 45, 0> on +z: x first gives (0, -1/2, sqrt(3)/2), then y by 45 degrees.
    const double c = std::sqrt(3.0) / 2.0 * std::sqrt(0.5);
    f = rotate(quatFromEuler(xyz, {30, 45, 0}), Vec3(0, 0, 1));
    CHECK_THAT(glm::distance(f, Vec3(c, -0.5, c)), WithinAbs(0.0, 1e-12));
    // Intrinsic ZYX with reversed angles is the same rotation as extrinsic xyz.
    CHECK_THAT(rotationDistanceDegrees(quatFromEuler(xyz, {10, 20, 30}),
                                       quatFromEuler(*parseEulerSequence("ZYX"), {30, 20, 10})),
               WithinAbs(0.0, 1e-12));
}

TEST_CASE("Euler round trips in all 24 conventions", "[euler]") {
    std::mt19937_64 rng(1234);
    for (const EulerSequence& seq : allEulerSequences()) {
        for (int n = 0; n < 200; ++n) {
            const Quat q = randomRotation(rng);
            const EulerAngles e = eulerFromQuat(seq, q);
            INFO(seq.name() << " " << e.x << "," << e.y << "," << e.z);
            CHECK_THAT(rotationDistanceDegrees(quatFromEuler(seq, e), q), WithinAbs(0.0, 1e-9));
            // Documented ranges.
            CHECK(e[0] > -180.0 - 1e-9);
            CHECK(e[0] <= 180.0 + 1e-9);
            CHECK(e[2] > -180.0 - 1e-9);
            CHECK(e[2] <= 180.0 + 1e-9);
            if (seq.isProper()) {
                CHECK(e[1] >= -1e-9);
                CHECK(e[1] <= 180.0 + 1e-9);
            } else {
                CHECK(e[1] >= -90.0 - 1e-9);
                CHECK(e[1] <= 90.0 + 1e-9);
            }
        }
    }
}

TEST_CASE("Euler round trips within 1e-6 degrees of gimbal lock", "[euler]") {
    std::mt19937_64 rng(77);
    std::uniform_real_distribution<double> outer(-179.0, 179.0);
    for (const EulerSequence& seq : allEulerSequences()) {
        const std::vector<double> lockAngles =
            seq.isProper() ? std::vector<double>{0.0, 180.0} : std::vector<double>{-90.0, 90.0};
        for (double lock : lockAngles) {
            for (double offset : {0.0, 1e-6, -1e-6, 1e-7, -1e-9}) {
                const double middle = lock + offset;
                if (seq.isProper() ? (middle < 0.0 || middle > 180.0) : std::abs(middle) > 90.0)
                    continue;
                const EulerAngles in(outer(rng), middle, outer(rng));
                const Quat q = quatFromEuler(seq, in);
                const EulerAngles out = eulerFromQuat(seq, q);
                INFO(seq.name() << " in " << in.x << "," << in.y << "," << in.z << " out " << out.x
                                << "," << out.y << "," << out.z);
                CHECK_THAT(rotationDistanceDegrees(quatFromEuler(seq, out), q),
                           WithinAbs(0.0, 1e-5));
                CHECK(gimbalLockDistanceDegrees(seq, out) < 1e-5);
            }
        }
        // Exactly at the lock the documented answer puts the whole turn in the first angle.
        const EulerAngles locked(30.0, seq.isProper() ? 0.0 : 90.0, 20.0);
        const EulerAngles out = eulerFromQuat(seq, quatFromEuler(seq, locked));
        INFO(seq.name());
        CHECK_THAT(out[2], WithinAbs(0.0, 1e-9));
        CHECK_THAT(rotationDistanceDegrees(quatFromEuler(seq, out), quatFromEuler(seq, locked)),
                   WithinAbs(0.0, 1e-6));
    }
}

TEST_CASE("eulerFromQuat unwraps to the triple nearest a previous one", "[euler]") {
    const EulerSequence yxz = *parseEulerSequence("YXZ");
    // Yaw 350 is the same rotation as -10: near a previous 340, the answer is 350.
    const Quat q = quatFromEuler(yxz, {350.0, 5.0, 0.0});
    const EulerAngles plain = eulerFromQuat(yxz, q);
    CHECK_THAT(plain[0], WithinAbs(-10.0, 1e-9));
    const EulerAngles near = eulerFromQuat(yxz, q, EulerAngles(340.0, 0.0, 0.0));
    CHECK_THAT(near[0], WithinAbs(350.0, 1e-9));
    CHECK_THAT(near[1], WithinAbs(5.0, 1e-9));
    // Several turns away still unwraps.
    const EulerAngles far = eulerFromQuat(yxz, q, EulerAngles(-725.0, 0.0, 0.0));
    CHECK_THAT(far[0], WithinAbs(-730.0, 1e-9));
    // The alternative solution (a + 180, 180 - b, c + 180) is chosen when nearer: pitch
    // 120 "over the top" written as (0, 120, 0) is canonically (180, 60, 180).
    const Quat over = quatFromEuler(yxz, {0.0, 120.0, 0.0});
    const EulerAngles canonical = eulerFromQuat(yxz, over);
    CHECK_THAT(std::abs(canonical[0]), WithinAbs(180.0, 1e-9));
    CHECK_THAT(canonical[1], WithinAbs(60.0, 1e-9));
    const EulerAngles continued = eulerFromQuat(yxz, over, EulerAngles(0.0, 100.0, 0.0));
    CHECK_THAT(glm::distance(continued, EulerAngles(0.0, 120.0, 0.0)), WithinAbs(0.0, 1e-9));
    // Near gimbal lock the third angle is held at the previous value.
    const Quat nearLock = quatFromEuler(yxz, {40.0, 90.0 - 1e-8, 25.0});
    const EulerAngles held = eulerFromQuat(yxz, nearLock, EulerAngles(38.0, 89.0, 25.0));
    CHECK_THAT(held[2], WithinAbs(25.0, 1e-6));
    CHECK_THAT(held[0], WithinAbs(40.0, 1e-5));
    CHECK_THAT(rotationDistanceDegrees(quatFromEuler(yxz, held), nearLock), WithinAbs(0.0, 1e-6));
}

TEST_CASE("Euler interpolation is per-channel linear", "[euler]") {
    const EulerAngles a(350.0, -10.0, 5.0), b(10.0, 30.0, -5.0);
    // A quarter of the way, worked by hand: 350 - 340/4, -10 + 40/4, 5 - 10/4.
    const EulerAngles m = lerpEuler(a, b, 0.25);
    CHECK_THAT(m[0], WithinAbs(265.0, 1e-12));  // sweeps 340 degrees, not 20
    CHECK_THAT(m[1], WithinAbs(0.0, 1e-12));
    CHECK_THAT(m[2], WithinAbs(2.5, 1e-12));
    const EulerAngles half = lerpEuler(a, b, 0.5);
    CHECK_THAT(half[0], WithinAbs(180.0, 1e-12));
    CHECK_THAT(half[1], WithinAbs(10.0, 1e-12));
    CHECK_THAT(half[2], WithinAbs(0.0, 1e-12));
}

TEST_CASE("gimbal lock distance", "[euler]") {
    const EulerSequence yxz = *parseEulerSequence("YXZ");
    const EulerSequence zxz = *parseEulerSequence("ZXZ");
    CHECK_THAT(gimbalLockDistanceDegrees(yxz, {0, 87, 0}), WithinAbs(3.0, 1e-12));
    CHECK_THAT(gimbalLockDistanceDegrees(yxz, {0, -88, 0}), WithinAbs(2.0, 1e-12));
    CHECK_THAT(gimbalLockDistanceDegrees(yxz, {0, 0, 0}), WithinAbs(90.0, 1e-12));
    CHECK_THAT(gimbalLockDistanceDegrees(zxz, {0, 178, 0}), WithinAbs(2.0, 1e-12));
    CHECK_THAT(gimbalLockDistanceDegrees(zxz, {0, 4, 0}), WithinAbs(4.0, 1e-12));
}
