#pragma once
/// `flypath import SCENE.blend [--camera NAME] [--every-frame] -o PATH.yaml`: an animated
/// Blender camera as a path file (blender/camera_import.h, blender/imported_path.h;
/// docs/blender.md, "`flypath import`").

#include <filesystem>
#include <iosfwd>
#include <string>

namespace flypath {

struct ImportOptions {
    std::filesystem::path scene;   ///< the .blend
    std::filesystem::path output;  ///< the path file to write
    std::string camera;            ///< empty: the scene's camera (or its only one)
    bool everyFrame = false;       ///< one key per frame
    std::string blender = "blender";
    bool verbose = false;  ///< `--verbose`: say on `err` what Blender is run on and read
};

/// Runs Blender headless to read the camera, writes the path file atomically, prints what it
/// wrote to `out` and what could not be carried (with the measured deviation) to `err` as
/// warnings. Returns 0; throws Error: BadInput (2: no such camera, no animation),
/// ToolMissing (4: no Blender), IoError (5: unreadable .blend, Blender failed, writing).
int runImport(const ImportOptions& options, std::ostream& out, std::ostream& err);

}  // namespace flypath
