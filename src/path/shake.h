#pragma once
/// Camera shake (`shake:` in a path file): hand-held motion added on top of any
/// orientation mode, as a function of path time only, so a frame's pose never depends on
/// which other frames were sampled or rendered with it.
///
/// Each of six channels (pitch, yaw and roll in the camera's own axes; x, y and z of an
/// offset in the camera's axes) is a sum of kShakeSines sinusoids, each with its own
/// frequency, drawn log-uniformly from one of kShakeSines equal parts of the band
/// [f / 1.25, f * 1.25] around `frequency` f, and its own phase, all drawn from splitmix64 seeded
/// by `seed` (with flypath's own mapping to doubles, so every machine draws the same numbers).
/// Amplitudes are set analytically: a sum of n sines of amplitude A with distinct frequencies has a
/// mean square of n A^2 / 2 over a long path, so A = rms * sqrt(2 / n) gives each channel its share
/// of the asked RMS. The rotation's variance is split 45 % pitch, 45 % yaw, 10 % roll (a hand rolls
/// a camera least); the offset's evenly over x, y and z. The rotation vector (pitch, yaw, roll) in
/// radians is applied after the mode's orientation, the offset rotated into the world by it; both
/// are scaled by the keys' `shake` fade. Every channel is smooth (infinitely differentiable) and
/// has zero mean.

#include <array>
#include <vector>

#include "path/camera_path.h"

namespace flypath {

/// Sinusoids per channel: enough that the sum looks irregular, few enough to be cheap.
constexpr int kShakeSines = 8;

/// splitmix64 (Steele, Lea and Flood): the next 64-bit output of the state.
std::uint64_t splitmix64(std::uint64_t& state);
/// A double in [0, 1) from the top 53 bits of a 64-bit number.
double unitInterval(std::uint64_t bits);

class CameraShake {
  public:
    explicit CameraShake(const ShakeSettings& settings);

    /// The shake's rotation vector (radians, camera axes: pitch about x, yaw about y, roll
    /// about z) at path time t, before any fade.
    Vec3 rotationAt(double t) const;
    /// The shake's offset (scene units, camera axes) at path time t, before any fade.
    Vec3 offsetAt(double t) const;
    /// `pose` shaken at its time, scaled by `fade`.
    void apply(Pose& pose, double fade) const;
    /// The RMS angular speed the shake adds (degrees per second, without fade), from the
    /// same closed form as its amplitudes.
    double rmsAngularSpeedDegrees() const;

  private:
    struct Sine {
        double amplitude = 0.0;
        double angularFrequency = 0.0;  ///< radians per second
        double phase = 0.0;
    };
    using Channel = std::array<Sine, kShakeSines>;
    static double valueOf(const Channel& c, double t);

    std::array<Channel, 3> rotation_{};
    std::array<Channel, 3> offset_{};
};

}  // namespace flypath
