#include "path/shake.h"

#include <cmath>

namespace flypath {
namespace {

/// The band's half-width as a factor: frequencies within [f / 1.25, f * 1.25].
constexpr double kBandFactor = 1.25;
/// Shares of the rotation's variance about the camera's x (pitch), y (yaw), z (roll).
constexpr double kRotationShares[3] = {0.45, 0.45, 0.10};

}  // namespace

std::uint64_t splitmix64(std::uint64_t& state) {
    state += 0x9E3779B97F4A7C15ULL;
    std::uint64_t z = state;
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
    return z ^ (z >> 31);
}

double unitInterval(std::uint64_t bits) {
    return static_cast<double>(bits >> 11) * 0x1.0p-53;
}

CameraShake::CameraShake(const ShakeSettings& settings) {
    std::uint64_t state = settings.seed;
    const auto fill = [&](Channel& channel, double rms) {
        const double amplitude = rms * std::sqrt(2.0 / kShakeSines);
        for (std::size_t k = 0; k < channel.size(); ++k) {
            Sine& s = channel[k];
            // Stratified: one frequency in each of kShakeSines equal (logarithmic) parts
            // of the band, so no two sines beat slowly against each other and the RMS
            // over a finite path stays near the closed form.
            const double part = (static_cast<double>(k) + unitInterval(splitmix64(state))) /
                                static_cast<double>(kShakeSines);
            const double spread = 2.0 * part - 1.0;
            s.amplitude = amplitude;
            s.angularFrequency = 2.0 * kPi * settings.frequency * std::pow(kBandFactor, spread);
            s.phase = 2.0 * kPi * unitInterval(splitmix64(state));
        }
    };
    const double angle = radians(settings.rotationDegrees);
    for (std::size_t c = 0; c < 3; ++c)
        fill(rotation_[c], angle * std::sqrt(kRotationShares[c]));
    for (std::size_t c = 0; c < 3; ++c)
        fill(offset_[c], settings.position / std::sqrt(3.0));
}

double CameraShake::valueOf(const Channel& c, double t) {
    double sum = 0.0;
    for (const Sine& s : c)
        sum += s.amplitude * std::sin(s.angularFrequency * t + s.phase);
    return sum;
}

Vec3 CameraShake::rotationAt(double t) const {
    return Vec3(valueOf(rotation_[0], t), valueOf(rotation_[1], t), valueOf(rotation_[2], t));
}

Vec3 CameraShake::offsetAt(double t) const {
    return Vec3(valueOf(offset_[0], t), valueOf(offset_[1], t), valueOf(offset_[2], t));
}

void CameraShake::apply(Pose& pose, double fade) const {
    if (fade == 0.0)
        return;
    const Vec3 turn = rotationAt(pose.time) * fade;
    const double angle = glm::length(turn);
    const Quat base = pose.orientation;
    if (angle > 0.0)
        pose.orientation = base * quatFromAxisAngle(turn / angle, angle);
    pose.position += rotate(base, offsetAt(pose.time) * fade);
}

double CameraShake::rmsAngularSpeedDegrees() const {
    double meanSquare = 0.0;
    for (const Channel& c : rotation_) {
        for (const Sine& s : c)
            meanSquare += 0.5 * s.amplitude * s.amplitude * s.angularFrequency * s.angularFrequency;
    }
    return degrees(std::sqrt(meanSquare));
}

}  // namespace flypath
