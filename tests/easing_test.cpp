// Easing at keys (issue 23): the warp h(u) of docs/interpolation.md applied to every
// interpolated quantity, under every orientation mode; rest at a key with ease 1; C1 kept
// by a symmetric ease; the key field's errors, each at its line and column.

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "path/easing.h"
#include "path/sampling.h"
#include "path_test_support.h"

using namespace flypath;
using flypath::test::dump;
using flypath::test::parse;
using flypath::test::yamlLines;
using Side = OrientationTrack::Side;

namespace {

CameraPath loaded(const std::string& text) {
    PathLoadResult r = parse(text);
    INFO(dump(r.diagnostics));
    REQUIRE_FALSE(hasErrors(r.diagnostics));
    return r.path;
}

/// Four keys with turns in three axes, fov changes and look_at targets; `ease1` and
/// `ease2` are the `ease` lines of keys 1 and 2 (or "" for none), `head` the
/// interpolation line.
std::string fourKeys(const char* head, const char* ease1, const char* ease2, bool lookAt = false) {
    const char* o0 = lookAt ? "    look_at: [0, 0, 5]" : "    quaternion: [1, 0, 0, 0]";
    const char* o1 =
        lookAt ? "    look_at: [4, 1, 6]" : "    euler: {order: YXZ, degrees: [40, 10, 0]}";
    const char* o2 =
        lookAt ? "    look_at: [9, -1, 2]" : "    euler: {order: YXZ, degrees: [100, -20, 15]}";
    const char* o3 =
        lookAt ? "    look_at: [12, 2, -3]" : "    euler: {order: YXZ, degrees: [170, 5, 0]}";
    return yamlLines({"fps: 24",
                      head,
                      "keys:",
                      "  - time: 0",
                      "    position: [0, 0, 0]",
                      o0,
                      "    fov: 60",
                      "  - time: 1.5",
                      "    position: [2, 0.5, 1]",
                      o1,
                      "    fov: 45",
                      ease1,
                      "  - time: 2.5",
                      "    position: [5, 1, 1]",
                      o2,
                      "    fov: 70",
                      ease2,
                      "  - time: 4",
                      "    position: [7, 0, -2]",
                      o3,
                      "    fov: 50"});
}

/// The cubic of docs/interpolation.md, written out again here.
double h(double u, double a, double b) {
    return (a + b - 2) * u * u * u + (3 - 2 * a - b) * u * u + a * u;
}

double peakOver(const std::function<double(double)>& f, double t0, double t1) {
    double peak = 0.0;
    for (int i = 0; i <= 4000; ++i)
        peak = std::max(peak, f(t0 + (t1 - t0) * i / 4000.0));
    return peak;
}

}  // namespace

TEST_CASE("an ease of 1 brings position and orientation to rest at the key", "[easing]") {
    for (OrientationMode mode : allOrientationModes()) {
        const bool lookAt = mode == OrientationMode::LookAt;
        const CameraPath plain = loaded(fourKeys("interpolation: {speed: keyed}", "", "", lookAt));
        const CameraPath eased =
            loaded(fourKeys("interpolation: {speed: keyed}", "    ease: 1", "", lookAt));
        const PathSampler before(plain, mode);
        const PathSampler after(eased, mode);
        const double linearPeak =
            peakOver([&](double t) { return glm::length(before.velocity(t)); }, 0.0, 4.0);
        const double angularPeak =
            peakOver([&](double t) { return glm::length(before.angularVelocity(t)); }, 0.0, 4.0);
        double linear = 0.0;
        double angular = 0.0;
        for (Side side : {Side::Before, Side::After, Side::Central}) {
            linear = std::max(linear, glm::length(after.velocity(1.5, side)));
            angular = std::max(angular, glm::length(after.angularVelocity(1.5, side)));
        }
        // The rest is physical, not only in the chain rule: the camera moves by O(dt^2)
        // from the key, so the displacement over dt falls a hundredfold over dt / 10.
        const auto moved = [&](double dt) {
            return glm::length(after.poseAt(1.5 + dt).position - after.poseAt(1.5).position) +
                   glm::length(after.poseAt(1.5 - dt).position - after.poseAt(1.5).position);
        };
        const double fall = moved(1e-3) / moved(1e-4);
        std::printf(
            "ease 1 at key 1, %s: speed at key / uneased peak: linear %.3g (peak %.4g "
            "units/s), angular %.3g (peak %.4g rad/s); displacement ratio dt/(dt/10) "
            "%.2f\n",
            std::string(toString(mode)).c_str(), linear / linearPeak, linearPeak,
            angular / angularPeak, angularPeak, fall);
        CHECK(linear < 1e-9 * linearPeak);
        CHECK(angular < 1e-9 * angularPeak);
        CHECK(fall > 90.0);
        CHECK(fall < 110.0);
    }
}

TEST_CASE("an eased path is the uneased one at the warped time, in every mode", "[easing]") {
    for (OrientationMode mode : allOrientationModes()) {
        const bool lookAt = mode == OrientationMode::LookAt;
        const CameraPath plain = loaded(fourKeys("interpolation: {speed: keyed}", "", "", lookAt));
        const CameraPath eased =
            loaded(fourKeys("interpolation: {speed: keyed}", "    ease: {in: 0.8, out: 0.3}",
                            "    ease: 0.6", lookAt));
        const PathSampler before(plain, mode);
        const PathSampler after(eased, mode);
        const double times[] = {0, 1.5, 2.5, 4};
        const double in[] = {0, 0.8, 0.6, 0};
        const double out[] = {0, 0.3, 0.6, 0};
        for (int f = 0; f < after.frameCount(); ++f) {
            const double t = frameTime(eased, f);
            std::size_t i = 0;
            while (i < 2 && t >= times[i + 1])
                ++i;
            const double span = times[i + 1] - times[i];
            const double warped =
                times[i] + h((t - times[i]) / span, 1 - out[i], 1 - in[i + 1]) * span;
            const Pose p = after.pose(f);
            const Pose q = before.poseAt(warped);
            INFO(toString(mode) << " frame " << f);
            REQUIRE(glm::length(p.position - q.position) < 1e-9);
            REQUIRE(degrees(angleBetween(p.orientation, q.orientation)) < 1e-9);
            REQUIRE(std::abs(p.fov - q.fov) < 1e-9);
        }
    }
}

TEST_CASE("eased slerp with linear positions matches the closed form", "[easing]") {
    const std::string text = yamlLines({
        "fps: 30",
        "interpolation: {orientation: slerp, position: linear}",
        "keys:",
        "  - time: 0",
        "    position: [0, 0, 0]",
        "    axis_angle: {axis: [0, 1, 0], degrees: 0}",
        "    ease: {out: 0.4}",
        "  - time: 2",
        "    position: [4, 2, 0]",
        "    axis_angle: {axis: [0, 1, 0], degrees: 90}",
        "    ease: 1",
        "  - time: 5",
        "    position: [4, 2, -6]",
        "    axis_angle: {axis: [1, 1, 0], degrees: 150}",
        "    ease: {in: 0.25}",
    });
    const CameraPath path = loaded(text);
    const std::vector<Pose> poses = sampleTrack(path, OrientationMode::Slerp);
    const double times[] = {0, 2, 5};
    const Vec3 positions[] = {Vec3(0, 0, 0), Vec3(4, 2, 0), Vec3(4, 2, -6)};
    const Quat rotations[] = {quatFromAxisAngle(Vec3(0, 1, 0), 0.0),
                              quatFromAxisAngle(Vec3(0, 1, 0), radians(90.0)),
                              quatFromAxisAngle(glm::normalize(Vec3(1, 1, 0)), radians(150.0))};
    const double a[] = {1 - 0.4, 1 - 1.0};   // 1 - out of the segment's first key
    const double b[] = {1 - 1.0, 1 - 0.25};  // 1 - in of its second
    double worstPosition = 0.0;
    double worstDegrees = 0.0;
    for (const Pose& p : poses) {
        const std::size_t i = p.time < 2.0 ? 0 : 1;
        const double s = h((p.time - times[i]) / (times[i + 1] - times[i]), a[i], b[i]);
        const Vec3 position = positions[i] + s * (positions[i + 1] - positions[i]);
        // slerp in closed form: q_i rotated by the fraction s of the relative turn.
        const Quat r = conjugate(rotations[i]) * rotations[i + 1];
        const double angle = 2.0 * std::acos(std::clamp(r.w, -1.0, 1.0));
        const Vec3 axis = glm::normalize(Vec3(r.x, r.y, r.z));
        const Quat q = rotations[i] * quatFromAxisAngle(axis, s * angle);
        worstPosition = std::max(worstPosition, glm::length(p.position - position));
        worstDegrees = std::max(worstDegrees, degrees(angleBetween(p.orientation, q)));
    }
    std::printf(
        "eased slerp + linear against the closed form over %zu frames: position %.3g "
        "units, orientation %.3g degrees\n",
        poses.size(), worstPosition, worstDegrees);
    CHECK(worstPosition < 1e-9);
    CHECK(worstDegrees < 1e-9);
}

TEST_CASE("a symmetric ease keeps squad-timed C1 at the key, an asymmetric one breaks it",
          "[easing]") {
    const auto jumpAt = [](const char* ease1) {
        const CameraPath path =
            loaded(fourKeys("interpolation: {orientation: squad-timed}", ease1, "    ease: 0.5"));
        const PathSampler s(path, OrientationMode::SquadTimed);
        const Vec3 before = s.angularVelocity(1.5, Side::Before);
        const Vec3 after = s.angularVelocity(1.5, Side::After);
        const Vec3 vb = s.velocity(1.5, Side::Before);
        const Vec3 va = s.velocity(1.5, Side::After);
        return std::make_pair(glm::length(after - before) / glm::length(before),
                              glm::length(va - vb) / glm::length(vb));
    };
    const auto uneased = jumpAt("");
    const auto symmetric = jumpAt("    ease: 0.5");
    const auto asymmetric = jumpAt("    ease: {in: 0.2, out: 0.6}");
    std::printf(
        "squad-timed jump at key 1 (relative, angular / linear): uneased %.3g / %.3g, "
        "ease 0.5 %.3g / %.3g, ease {in: 0.2, out: 0.6} %.3g / %.3g\n",
        uneased.first, uneased.second, symmetric.first, symmetric.second, asymmetric.first,
        asymmetric.second);
    CHECK(symmetric.first < 1e-6);
    CHECK(symmetric.second < 1e-9);
    // The rates are scaled by 1 - in = 0.8 before and 1 - out = 0.4 after: a jump of half.
    CHECK(asymmetric.first == Approx(0.5).margin(1e-6));
    CHECK(asymmetric.second == Approx(0.5).margin(1e-9));
}

TEST_CASE("ease leaves a path without it unchanged, bit for bit", "[easing]") {
    const CameraPath plain = loaded(fourKeys("interpolation: {speed: keyed}", "", ""));
    const CameraPath zero =
        loaded(fourKeys("interpolation: {speed: keyed}", "    ease: 0", "    ease: {in: 0}"));
    CHECK_FALSE(hasEasing(zero));
    const std::vector<Pose> a = sampleTrack(plain, OrientationMode::Squad);
    const std::vector<Pose> b = sampleTrack(zero, OrientationMode::Squad);
    REQUIRE(a.size() == b.size());
    for (std::size_t i = 0; i < a.size(); ++i) {
        REQUIRE(a[i].position == b[i].position);
        REQUIRE(a[i].orientation == b[i].orientation);
    }
}

TEST_CASE("ease values out of range are errors at the value", "[easing][yaml]") {
    const auto keysWith = [](const char* ease, const char* head = "interpolation: {speed: keyed}") {
        return parse(yamlLines({head, "keys:", "  - time: 0", "    position: [0, 0, 0]",
                                "    quaternion: [1, 0, 0, 0]", ease, "  - time: 1",
                                "    position: [1, 0, 0]", "    quaternion: [1, 0, 0, 0]"}));
    };
    REQUIRE_ERROR_AT(keysWith("    ease: 1.5"), 6, 11, "'ease' must be between 0 and 1");
    REQUIRE_ERROR_AT(keysWith("    ease: -0.1"), 6, 11, "got -0.1");
    REQUIRE_ERROR_AT(keysWith("    ease: {in: 2, out: 0.5}"), 6, 16, "'ease' 'in' must be");
    REQUIRE_ERROR_AT(keysWith("    ease: {out: -1}"), 6, 17, "'ease' 'out' must be");
    REQUIRE_ERROR_AT(keysWith("    ease: {}"), 6, 11, "needs 'in' or 'out'");
    REQUIRE_ERROR_AT(keysWith("    ease: slow"), 6, 11, "'ease'");
    REQUIRE_ERROR_AT(keysWith("    ease: {inn: 0.5}"), 6, 12, "inn");
    REQUIRE_ERROR_AT(keysWith("    ease: 0.5", "interpolation: {speed: constant}"), 6, 5,
                     "speed: constant");
    const PathLoadResult asymmetric = keysWith("    ease: {in: 0.2, out: 0.6}");
    REQUIRE_FALSE(hasErrors(asymmetric.diagnostics));
    REQUIRE_WARNING_AT(asymmetric, 6, 5, "not C1 at this key");
    const PathLoadResult symmetric = keysWith("    ease: {in: 0.5, out: 0.5}");
    CHECK(flypath::test::countOf(symmetric.diagnostics, Severity::Warning) == 0);
}
