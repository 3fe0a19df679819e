#pragma once
/// Checks of a parsed path that depend on its orientation mode (used by the
/// loader, and by commands that override the mode). See checkPathForMode in
/// path/path_file.h.

#include <string>
#include <vector>

#include "core/error.h"
#include "path/camera_path.h"

namespace flypath {

/// "key 3 (line 14)": how messages name a key (0-based index as in `check`).
std::string describeKey(const CameraPath& path, std::size_t index);

/// Under `look-at`, an error for every key without look_at (at the key).
/// Keys whose `keyHasForm` entry is false (no orientation at all: already an
/// error of its own) are skipped.
std::vector<Diagnostic> lookAtRequirementErrors(const CameraPath& path, OrientationMode mode,
                                                const std::vector<bool>& keyHasForm);

/// How a turn looks from the camera, from the rotation vector of the turn in
/// camera-local axes: "a turn to the right", "pitching up", ... or "" when no
/// axis dominates.
std::string describeTurnDirection(const Vec3& localAxis);

}  // namespace flypath
