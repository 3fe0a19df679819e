#pragma once
/// The orientation interpolation modes a path can use, and their names (the path file's
/// `interpolation: {orientation: ...}` and the command line's `--orientation`).

#include <string_view>
#include <vector>

#include "core/enum_names.h"

namespace flypath {

/// LookAt is not a quaternion track: the path stage aims the camera at interpolated targets.
enum class OrientationMode { Squad, SquadTimed, Spline, Tcb, Slerp, Nlerp, Euler, LookAt };

/// "squad", "squad-timed", "spline", "tcb", "slerp", "nlerp", "euler", "look-at", in this
/// order.
const EnumNames<OrientationMode>& orientationModeNames();
std::string_view toString(OrientationMode mode);
bool parseOrientationMode(std::string_view name, OrientationMode& mode);
/// Every mode, in the order of orientationModeNames().
const std::vector<OrientationMode>& allOrientationModes();

}  // namespace flypath
