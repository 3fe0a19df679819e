// Camera shake: its RMS angle and offset, its band, its zero mean, determinism
// (a frame's pose depends only on its time) and the fade by the keys' `shake`.

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>

#include "path/sampling.h"
#include "path/shake.h"
#include "path_test_support.h"

using namespace flypath;

namespace {

Keyframe keyAt(double time, const Vec3& position) {
    Keyframe k;
    k.time = time;
    k.position = position;
    k.orientation = quatFromAxisAngle(Vec3(0, 1, 0), radians(20.0 * time / 60.0));
    return k;
}

/// 60 s along a straight line, turning slowly, at 50 fps.
CameraPath longPath(const ShakeSettings& shake) {
    CameraPath p;
    p.fps = 50.0;
    p.keys = {keyAt(0, Vec3(0, 1, 0)), keyAt(20, Vec3(10, 1, 20)), keyAt(40, Vec3(20, 1, 40)),
              keyAt(60, Vec3(30, 1, 60))};
    p.shake = shake;
    return p;
}

/// The frequency (Hz) where the power of `values` sampled at `rate` peaks, on a grid.
double peakFrequency(const std::vector<double>& values, double rate) {
    double best = 0.0;
    double bestPower = -1.0;
    for (double f = 0.05; f <= 0.5 * rate; f += 0.01) {
        double c = 0.0;
        double s = 0.0;
        for (std::size_t i = 0; i < values.size(); ++i) {
            c += values[i] * std::cos(2.0 * kPi * f * static_cast<double>(i) / rate);
            s += values[i] * std::sin(2.0 * kPi * f * static_cast<double>(i) / rate);
        }
        if (c * c + s * s > bestPower) {
            bestPower = c * c + s * s;
            best = f;
        }
    }
    return best;
}

}  // namespace

TEST_CASE("splitmix64 gives its published sequence", "[shake]") {
    // The first outputs for seed 1234567 (Vigna's reference splitmix64.c).
    std::uint64_t state = 1234567;
    CHECK(splitmix64(state) == 6457827717110365317ULL);
    CHECK(splitmix64(state) == 3203168211198807973ULL);
    CHECK(unitInterval(0) == 0.0);
    CHECK(unitInterval(~0ULL) < 1.0);
}

TEST_CASE("shake has the asked RMS angle and offset, its band, and zero mean", "[shake]") {
    for (std::uint64_t seed : {0ULL, 7ULL, 123456789ULL}) {
        for (double frequency : {0.7, 3.0}) {
            ShakeSettings settings;
            settings.rotationDegrees = 1.5;
            settings.position = 0.05;
            settings.frequency = frequency;
            settings.seed = seed;
            const CameraPath shaken = longPath(settings);
            const CameraPath still = longPath(ShakeSettings{});
            const std::vector<Pose> a = sampleTrack(shaken, OrientationMode::Squad);
            const std::vector<Pose> b = sampleTrack(still, OrientationMode::Squad);
            REQUIRE(a.size() == b.size());
            double angleSquares = 0.0;
            double offsetSquares = 0.0;
            Vec3 offsetSum(0.0);
            std::vector<double> sideways;
            for (std::size_t i = 0; i < a.size(); ++i) {
                const double angle = angleBetween(a[i].orientation, b[i].orientation);
                angleSquares += angle * angle;
                const Vec3 offset = a[i].position - b[i].position;
                offsetSquares += glm::dot(offset, offset);
                offsetSum += offset;
                sideways.push_back(glm::dot(offset, rotate(b[i].orientation, Vec3(1, 0, 0))));
            }
            const double n = static_cast<double>(a.size());
            const double rmsAngle = degrees(std::sqrt(angleSquares / n));
            const double rmsOffset = std::sqrt(offsetSquares / n);
            const double peak = peakFrequency(sideways, shaken.fps);
            std::printf(
                "shake seed %llu at %g Hz over 60 s: RMS angle %.4f deg (asked 1.5), "
                "RMS offset %.5f (asked 0.05), offset spectrum peak %.2f Hz, "
                "mean offset %.2g\n",
                static_cast<unsigned long long>(seed), frequency, rmsAngle, rmsOffset, peak,
                glm::length(offsetSum / n));
            CHECK(std::abs(rmsAngle / 1.5 - 1.0) < 0.2);
            CHECK(std::abs(rmsOffset / 0.05 - 1.0) < 0.2);
            CHECK(peak > frequency / 1.5);
            CHECK(peak < frequency * 1.5);
            CHECK(glm::length(offsetSum / n) < 0.1 * rmsOffset);
        }
    }
}

TEST_CASE("a shaken frame's pose depends only on its time", "[shake]") {
    ShakeSettings settings;
    settings.rotationDegrees = 2.0;
    settings.position = 0.1;
    settings.frequency = 2.0;
    settings.seed = 42;
    CameraPath path = longPath(settings);
    const std::vector<Pose> whole = sampleTrack(path, OrientationMode::Squad);
    for (int frame : {0, 1, 777, 1500, 2999}) {
        const PathSampler alone(path, OrientationMode::Squad);
        const Pose p = alone.pose(frame);
        const Quat q =
            dot(p.orientation, whole[frame].orientation) < 0 ? -p.orientation : p.orientation;
        CHECK(p.position == whole[frame].position);
        CHECK(q == whole[frame].orientation);
    }
    // The same seed gives the same shake; another seed another one.
    path.shake.seed = 43;
    CHECK(sampleTrack(path, OrientationMode::Squad)[100].position != whole[100].position);
}

TEST_CASE("shake is smooth and fades with the keys' shake factor", "[shake]") {
    ShakeSettings settings;
    settings.rotationDegrees = 2.0;
    settings.position = 0.1;
    settings.frequency = 2.0;
    CameraPath path = longPath(settings);
    for (Keyframe& k : path.keys)
        k.shake = 0.0;
    const std::vector<Pose> none = sampleTrack(path, OrientationMode::Slerp);
    path.shake = ShakeSettings{};
    const std::vector<Pose> still = sampleTrack(path, OrientationMode::Slerp);
    for (std::size_t i = 0; i < none.size(); i += 97)
        CHECK(none[i].position == still[i].position);
    // The closed form of the shake's angular speed matches a finite difference.
    const CameraShake shake(settings);
    double squares = 0.0;
    const int n = 60000;
    for (int i = 0; i < n; ++i) {
        const double t = 60.0 * i / n;
        const Vec3 w = (shake.rotationAt(t + 1e-6) - shake.rotationAt(t - 1e-6)) / 2e-6;
        squares += glm::dot(w, w);
    }
    const double measured = degrees(std::sqrt(squares / n));
    CHECK(measured == Approx(shake.rmsAngularSpeedDegrees()).epsilon(0.2));
}
