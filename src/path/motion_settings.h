#pragma once
/// The path file's camera-motion settings beyond the keys: `follow:` (how the
/// follow orientation mode looks ahead and banks) and `shake:` (hand-held
/// motion on top of any mode). docs/path-files.md describes the fields,
/// docs/interpolation.md what they compute.

#include <cstdint>

namespace flypath {

/// `follow: {look_ahead: S, bank: F, max_bank: DEG}`.
struct FollowSettings {
    /// Seconds: aim at the curve's point this far ahead instead of along its tangent.
    double lookAhead = 0.0;
    /// F in bank = atan(F a_lat / 9.81); 0 never banks, 1 is a coordinated turn.
    double bank = 0.0;
    /// |bank| never exceeds this many degrees, in (0, 90).
    double maxBankDegrees = 45.0;
};

/// `shake: {rotation: DEG, position: UNITS, frequency: HZ, seed: N}`.
struct ShakeSettings {
    double rotationDegrees = 0.0;  ///< RMS rotation angle over the path
    double position = 0.0;         ///< RMS position offset, scene units
    double frequency = 2.0;        ///< Hz, the centre of the shake's band
    std::uint64_t seed = 0;
    bool active() const { return rotationDegrees > 0.0 || position > 0.0; }
};

}  // namespace flypath
