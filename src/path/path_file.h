#pragma once
/// Loading and validating path files (YAML). Every problem in a file is
/// collected with its location; errors make the load fail as a whole.

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "core/error.h"
#include "path/camera_path.h"

namespace flypath {

struct PathLoadResult {
    CameraPath path;                      ///< valid only when !hasErrors(diagnostics)
    std::vector<Diagnostic> diagnostics;  ///< errors and warnings, in file order
};

/// Parses a path from YAML text. Collects every problem: YAML syntax, unknown
/// keys (with a did-you-mean), wrong types, values out of range, key times,
/// orientation forms, a named scene file that does not exist, then the checks
/// of checkPathForMode for the file's own orientation mode. `fileName` is used in messages and to
/// resolve `scene:` relative to the file's folder.
PathLoadResult parsePathText(const std::string& yamlText, const std::filesystem::path& fileName);
/// The largest path file flypath reads: 64 MiB (docs/path-files.md, "Errors and warnings").
constexpr std::uintmax_t kMaxPathFileBytes = 64u * 1024 * 1024;

/// Reads and parses a path file. A file that is missing, unreadable, not a
/// regular file (a directory, /dev/zero, a pipe) or larger than
/// kMaxPathFileBytes is an error diagnostic, and nothing of it is read.
PathLoadResult loadPathFile(const std::filesystem::path& file);
/// loadPathFile, throwing InputError when there are errors.
CameraPath loadPathFileOrThrow(const std::filesystem::path& file,
                               std::vector<Diagnostic>* warnings = nullptr);

/// loadPathFileOrThrow for a command that may override the orientation mode:
/// with `mode` set (and different from the file's), the file's mode-dependent
/// warnings are replaced by those for `mode`, its errors (a look-at mode on
/// keys without look_at) throw, and the returned path's `orientation` is `mode`.
CameraPath loadPathFileForMode(const std::filesystem::path& file,
                               const std::optional<OrientationMode>& mode,
                               std::vector<Diagnostic>* warnings = nullptr);

/// The problems that depend on the orientation mode (the file's, or one chosen
/// on the command line), for a path without structural errors: errors when
/// `look-at` meets a key without look_at or a view direction that degenerates
/// between keys; warnings for turns of 180 degrees or more between keys, Euler
/// keys within 5 degrees of gimbal lock under `euler`, and `speed: constant`
/// on segments without length. Each carries the location of the key concerned.
std::vector<Diagnostic> checkPathForMode(const CameraPath& path, OrientationMode mode);

}  // namespace flypath
