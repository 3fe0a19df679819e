#pragma once
/// `OUTDIR/farm/render.yaml`: what `flypath farm` set up an OUTDIR to render
/// (the path file, the render options that change pixels, the chunk size), so
/// that `flypath status OUTDIR`, and resubmit.sh through it, can tell which
/// frames and chunks are done without being told again.

#include <filesystem>
#include <optional>
#include <string>

#include "render/blender/blender_backend.h"
#include "render/povray/povray.h"
#include "render/renderer.h"
#include "rotation/orientation_track.h"

namespace flypath {

struct FarmSettings {
    std::filesystem::path pathFile;  ///< absolute
    std::optional<OrientationMode> orientation;
    std::string frames;  ///< `--frames` spec; empty: every frame
    std::string size;    ///< `--size WxH`; empty: the path's
    RenderQuality quality = RenderQuality::Preview;
    /// The programs the tasks run (`--povray`; blender.program `--blender`): written as a
    /// record. `flypath status` never runs a program read from here (others may write a
    /// shared OUTDIR); it compares them with its own.
    std::string povray = "povray";
    /// `--renderer`; unset: the one the path names (chooseRenderer), as the tasks choose.
    std::optional<Renderer> renderer;
    BlenderRenderOptions blender;  ///< `--blender`, `--engine`, `--samples` (Blender paths)
    int chunkSize = 1;
};

/// OUTDIR/farm.
std::filesystem::path farmDir(const std::filesystem::path& outDir);
/// OUTDIR/farm/render.yaml.
std::filesystem::path farmSettingsFile(const std::filesystem::path& outDir);

/// Writes OUTDIR/farm/render.yaml atomically. Throws Error(IoError).
void writeFarmSettings(const std::filesystem::path& outDir, const FarmSettings& settings);

/// Reads OUTDIR/farm/render.yaml: nothing when there is none (an OUTDIR
/// `flypath farm` did not make). Throws Error(IoError) naming the file when
/// it cannot be read or is not such a file.
std::optional<FarmSettings> readFarmSettings(const std::filesystem::path& outDir);

}  // namespace flypath
