#pragma once
/// Loading and validating path files (YAML). Every problem in a file is
/// collected with its location; errors make the load fail as a whole.

#include <filesystem>
#include <string>
#include <vector>

#include "core/error.h"
#include "path/camera_path.h"

namespace flypath {

struct PathLoadResult {
    CameraPath path;                       ///< valid only when !hasErrors(diagnostics)
    std::vector<Diagnostic> diagnostics;   ///< errors and warnings, in file order
};

/// Parses a path from YAML text. `fileName` is used in messages and to resolve
/// `scene:` relative to the file's folder.
PathLoadResult parsePathText(const std::string& yamlText, const std::filesystem::path& fileName);
/// Reads and parses a path file. An unreadable file is an error diagnostic.
PathLoadResult loadPathFile(const std::filesystem::path& file);
/// loadPathFile, throwing InputError when there are errors.
CameraPath loadPathFileOrThrow(const std::filesystem::path& file,
                               std::vector<Diagnostic>* warnings = nullptr);

}  // namespace flypath
