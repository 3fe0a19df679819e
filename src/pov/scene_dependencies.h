#pragma once
/// The files a POV-Ray scene reads, as far as they can be found without
/// running POV-Ray: what the render manifest hashes so that editing an
/// included file re-renders the frames.

#include <filesystem>
#include <string>
#include <vector>

namespace flypath {

/// The scene file itself, then every `#include "NAME"` it reaches
/// (recursively) and every other quoted name in those files that is an
/// existing file (image maps, height fields, fonts). Names resolve as POV-Ray
/// resolves them: relative to the scene's folder, then to each of
/// `libraryPaths` in order. Includes built from expressions (`concat(...)`)
/// cannot be resolved and are not listed. Comments are skipped. Each file
/// appears once, in the order first reached; the result is deterministic.
std::vector<std::filesystem::path> sceneDependencies(
    const std::filesystem::path& scene, const std::vector<std::filesystem::path>& libraryPaths);

/// The name under which a dependency's content is hashed, independent of
/// where the scene and POV-Ray are installed: a file under the scene's folder
/// relative to it (`parts.inc`), else a file in POV-Ray's library path as
/// `<library>/NAME` (relative to the deepest of `libraryPaths` holding it),
/// else relative to the scene's folder (`../textures/wood.png`). The same scene folder copied to
/// another mount point gives the same names.
std::string portableDependencyName(const std::filesystem::path& file,
                                   const std::filesystem::path& scene,
                                   const std::vector<std::filesystem::path>& libraryPaths);

}  // namespace flypath
