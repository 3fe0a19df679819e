#pragma once
/// `flypath render PATH.yaml`: path file -> poses -> frames in OUTDIR.

#include <filesystem>
#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

#include "commands/clearance_check.h"
#include "image/sequence_types.h"  // kDefaultCrf (no OpenImageIO)
#include "path/camera_path.h"
#include "render/manifest.h"

#include "core/enum_names.h"
#include "render/blender/blender_backend.h"
#include "render/render_runner.h"
#include "render/renderer.h"
#include "rotation/orientation_track.h"

namespace flypath {

struct RenderCommandOptions {
    std::filesystem::path pathFile;
    std::filesystem::path outDir;                ///< empty: out/<path file's stem>
    std::optional<OrientationMode> orientation;  ///< overrides the path's mode
    std::string frames;                          ///< `--frames` spec; empty: all
    std::string size;                            ///< `--size WxH`; empty: the path's
    /// Progress style; unset: a bar when stdout is a terminal, else lines.
    std::optional<ProgressStyle> progress;
    bool assemble = true;   ///< run `flypath assemble` at the end (`--no-assemble`)
    bool report = true;     ///< write OUTDIR/index.html at the end (`--no-report`)
    int crf = kDefaultCrf;  ///< the MP4's H.264 quality (`--crf`)
    /// `--chunk-size N --chunk-index K`: render only the K-th run of N frames
    /// of the selection (frameChunk); a chunked render never assembles.
    std::optional<int> chunkSize;
    std::optional<int> chunkIndex;
    RenderOptions render;              ///< jobs, threads, quality, force, fail-fast, timeout
    std::optional<Renderer> renderer;  ///< `--renderer`
    BlenderRenderOptions blender;      ///< `--blender`, `--engine`, `--samples`
    /// `--clearance D`: measured before the frames (the render goes on), its curve on the
    /// report page and in OUTDIR/report/clearance.csv; not with --chunk-size.
    std::optional<ClearanceCheckOptions> clearance;
};

/// `--chunk-index`, or when it is not given, the SLURM_ARRAY_TASK_ID a Slurm
/// array task runs with (`slurmArrayTaskId`, null when unset). Throws
/// Error(BadInput) when a chunk size has no index, an index no size, or the
/// variable is not a whole number.
std::optional<int> chunkIndexFor(const std::optional<int>& chunkSize,
                                 const std::optional<int>& chunkIndex,
                                 const char* slurmArrayTaskId);

/// OUTDIR for a path file when none is given: `out/<stem>`.
std::filesystem::path defaultOutDir(const std::filesystem::path& pathFile);

/// What `render` and `emit` both start from: the path loaded (its warnings, for the
/// chosen mode, printed on `err`), every frame's pose, the render options with `--size`
/// and `--frames` applied, and the output directory.
/// The longest path (in frames) whose render writes a report page: above it a
/// note says there is none (the page holds every frame of the path).
constexpr int kReportPageMaxFrames = 100000;

struct PreparedFrames {
    CameraPath path;
    std::vector<Pose> poses;
    RenderOptions render;
    std::filesystem::path outDir;
};

/// The frame naming follows the path's frame count (FrameNaming::forFrames),
/// from `render.naming`'s start number when it is set.
/// Throws InputError for a bad path file and Error (bad input) for a bad size or frame spec.
PreparedFrames prepareFrames(const std::filesystem::path& pathFile,
                             const std::filesystem::path& outDir,
                             const std::optional<OrientationMode>& orientation,
                             const std::string& frames, const std::string& size,
                             RenderOptions render, std::ostream& err);

/// What the manifest records about this render (render/output_folder.h): the
/// path file (absolute, links resolved), mode, fps, start time, size, quality, frame count,
/// the selection and the frame naming.
RenderRecord renderRecord(const PreparedFrames& prepared, const RenderCommandOptions& options);

/// Runs the command. The last line on `out` is always `rendered N, skipped M,
/// failed K` once rendering has begun; failed frames are listed on `err`
/// before it. Returns 0, FramesFailed (3) or Interrupted (130); throws Error
/// for bad input (2), a missing povray (4) or I/O trouble (5).
int runRender(const RenderCommandOptions& options, std::ostream& out, std::ostream& err);

}  // namespace flypath
