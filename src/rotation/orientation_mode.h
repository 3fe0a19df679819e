#pragma once
/// The orientation interpolation modes a path can use, and their names (the path file's
/// `interpolation: {orientation: ...}` and the command line's `--orientation`).

#include <string_view>
#include <vector>

#include "core/enum_names.h"

namespace flypath {

/// LookAt and Follow are not quaternion tracks of keys: the path stage aims the camera at
/// interpolated targets (LookAt) or along the direction of travel (Follow).
enum class OrientationMode { Squad, SquadTimed, Spline, Tcb, Slerp, Nlerp, Euler, LookAt, Follow };

/// "squad", "squad-timed", "spline", "tcb", "slerp", "nlerp", "euler", "look-at", "follow",
/// in this order.
const EnumNames<OrientationMode>& orientationModeNames();
std::string_view toString(OrientationMode mode);
bool parseOrientationMode(std::string_view name, OrientationMode& mode);
/// Every mode that interpolates the keys' orientations, in the order of
/// orientationModeNames(): all but follow (which ignores them).
const std::vector<OrientationMode>& allOrientationModes();

}  // namespace flypath
