#pragma once
/// Euler angles in the 24 conventions scipy names: an upper-case sequence
/// ("YXZ") is intrinsic (rotating axes), a lower-case one ("xyz") extrinsic
/// (fixed world axes). Angles are in degrees. Extrinsic "xyz" [a, b, c] equals
/// POV-Ray's `rotate <a, b, c>`: R = Rz(c) Ry(b) Rx(a); intrinsic "XYZ" is
/// Rx(a) Ry(b) Rz(c).

#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "rotation/quaternion.h"

namespace flypath {

struct EulerSequence {
    std::array<int, 3> axes{0, 1, 2};  ///< 0 = x, 1 = y, 2 = z, in the order written.
    bool intrinsic = true;

    /// scipy's name: "XYZ" for intrinsic, "xyz" for extrinsic.
    std::string name() const;
    /// Proper Euler (first axis == last axis, e.g. "ZXZ") rather than Tait-Bryan.
    bool isProper() const { return axes[0] == axes[2]; }
    bool operator==(const EulerSequence& o) const {
        return axes == o.axes && intrinsic == o.intrinsic;
    }
};

/// Parses one of the 24 names ("XYZ", "zxz", ...); nullopt otherwise.
std::optional<EulerSequence> parseEulerSequence(std::string_view name);
/// All 24 sequences: the 12 intrinsic ones then the 12 extrinsic ones, each in
/// the order XYZ, XZY, YXZ, YZX, ZXY, ZYX, XYX, XZX, YXY, YZY, ZXZ, ZYZ.
const std::vector<EulerSequence>& allEulerSequences();

/// Angles in degrees, in the order the sequence is written.
using EulerAngles = glm::dvec3;

Quat quatFromEuler(const EulerSequence& seq, const EulerAngles& degrees);

/// The Euler triple of q in `seq`. Normal range: first and third angle in
/// (-180, 180], middle angle in [-90, 90] (Tait-Bryan) or [0, 180] (proper).
/// At gimbal lock (middle angle within ~1e-7 rad of its limit) the third angle
/// is set to 0 and the whole rotation goes into the first angle.
/// With `nearest`, returns instead the equivalent triple closest to it
/// (each angle shifted by multiples of 360, and the alternative solution of
/// the two considered), which is what unwrapping for interpolation needs.
EulerAngles eulerFromQuat(const EulerSequence& seq, const Quat& q,
                          const std::optional<EulerAngles>& nearest = std::nullopt);

/// How far, in degrees, the middle angle of `angles` is from gimbal lock.
double gimbalLockDistanceDegrees(const EulerSequence& seq, const EulerAngles& angles);

/// Per-channel linear interpolation: the naive method, exactly a + (b - a) t.
inline EulerAngles lerpEuler(const EulerAngles& a, const EulerAngles& b, double t) {
    return a + (b - a) * t;
}

}  // namespace flypath
